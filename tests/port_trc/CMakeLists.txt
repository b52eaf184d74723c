namo_add_test(port_trc_test
  SOURCES trc_reader_test.cpp trc_writer_test.cpp trc_replay_test.cpp
  LIBS namo_port_host
  HOST_ONLY)
