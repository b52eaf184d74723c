# Host port helpers every writer and message goes through: atomic files,
# staged output directories, printable echoes and JSON strings.
namo_add_test(port_host_test HOST_ONLY
  SOURCES text_test.cpp atomic_file_test.cpp urdf_numbers_test.cpp
  LIBS namo_port_host)
