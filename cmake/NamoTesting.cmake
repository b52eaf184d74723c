# namo_add_test(NAME SOURCES... LIBS... [HOST_ONLY] [FILTER gtest-filter] [LABELS ...])
# A GoogleTest executable. Portable tests run on every Linux target (host and
# aarch64 under qemu-user); HOST_ONLY ones need host libraries (parsers,
# reference implementations such as Qhull or KDL) and build only on the host.
# FILTER keeps only the matching tests (e.g. the few worth qemu's time).
function(namo_add_test name)
  cmake_parse_arguments(ARG "HOST_ONLY" "FILTER" "SOURCES;LIBS;LABELS" ${ARGN})
  if(ARG_HOST_ONLY AND NOT NAMO_TARGET STREQUAL "host")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE namo_test_support ${ARG_LIBS}
                        GTest::gtest namo_determinism namo_warnings)
  if(NAMO_TARGET STREQUAL "host")
    set(_mode POST_BUILD)
  else()
    set(_mode PRE_TEST)   # discover under the emulator at test time
  endif()
  set(_filter "")
  if(ARG_FILTER)
    set(_filter TEST_FILTER ${ARG_FILTER})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE ${_mode} DISCOVERY_TIMEOUT 120 ${_filter}
                       PROPERTIES LABELS "${ARG_LABELS};${NAMO_TARGET}"
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# namo_add_benchmark(NAME SOURCES... LIBS...): Google Benchmark, host only.
# Benchmarks print figures; they are never run as pass/fail tests.
function(namo_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT NAMO_HOST_TOOLS OR NOT NAMO_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark
                        namo_determinism namo_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR}/bench)
endfunction()
