namo_add_test(common_test
  SOURCES status_test.cpp fixed_vector_test.cpp binary_heap_test.cpp
          ring_buffer_test.cpp dmath_test.cpp
  LIBS namo_common)
