# libFuzzer targets. Clang only; two ways in:
#
#  1. Standalone (the usual one): configures the whole tree with clang,
#     ASan + UBSan and fuzzer instrumentation, tests off (only the fuzz
#     targets and what they link get built):
#       cmake -S tools/fuzz -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#             -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
#       cmake --build build/fuzz --target trc_fuzz
#       build/fuzz/bin/trc_fuzz -max_total_time=180 tests/fuzz_corpus/trc
#     tools/fuzz/run_fuzzers.sh SECONDS builds them all and runs each (CI:
#     the fuzz stage of tools/test_all.sh).
#  2. From the main build when CMAKE_CXX_COMPILER_ID is Clang (the targets
#     then build without sanitizers unless NAMO_SANITIZE is on).
#
# Adding a fuzzer: one namo_add_fuzzer(...) call at the end of this file, a
# source tools/fuzz/<name>.cpp defining LLVMFuzzerTestOneInput, and a seed
# corpus in tests/fuzz_corpus/<name>/. List only the sources and libraries
# the target needs, so a fuzz build compiles little of the tree.

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR AND NOT NAMO_FUZZ_STANDALONE)
  # Standalone: this folder is the top-level project (tested by directory,
  # not by NAMO_TARGET, which the tree below leaves in the cache: testing it
  # made every re-configure skip project() and fail to generate).
  cmake_minimum_required(VERSION 3.25)
  project(namo_fuzz LANGUAGES C CXX)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "tools/fuzz needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  set(NAMO_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(NAMO_SANITIZE ON CACHE BOOL "" FORCE)
  set(NAMO_FUZZ_STANDALONE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. namo)
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

if(NAMO_FUZZ_STANDALONE)
  # Other modules' code is built with clang here only to be linked; a clang-
  # only warning in it must not stop the fuzzers.
  target_compile_options(namo_warnings INTERFACE -Wno-error)
endif()

# namo_add_fuzzer(NAME SOURCES... LIBS...): a libFuzzer executable in bin/.
function(namo_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} namo_determinism namo_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# Every reader of the host port, with what it needs (port/host/*.cpp):
# one library for all harnesses.
if(NOT TARGET namo_port_host)
  return()
endif()

# TRC reader (port/host/trc_reader.cpp): corpus tests/fuzz_corpus/trc/.
namo_add_fuzzer(trc_fuzz SOURCES trc_fuzz.cpp LIBS namo_port_host)

# Scene loader (port/host/scene_io.cpp) and the core checkers on what it
# accepts: corpus tests/fuzz_corpus/scene/.
namo_add_fuzzer(scene_fuzz SOURCES scene_fuzz.cpp LIBS namo_port_host)

# Plan reader (port/host/plan_io.cpp) and the plan checker: tests/fuzz_corpus/plan/.
namo_add_fuzzer(plan_fuzz SOURCES plan_fuzz.cpp LIBS namo_port_host)

# URDF reader and chain extraction (port/host/urdf_chain.cpp): tests/fuzz_corpus/urdf/.
namo_add_fuzzer(urdf_fuzz SOURCES urdf_fuzz.cpp LIBS namo_port_host)

# OBJ mesh reader and writer (port/host/obj_mesh.cpp): tests/fuzz_corpus/obj/.
namo_add_fuzzer(obj_fuzz SOURCES obj_fuzz.cpp LIBS namo_port_host)

# namosim SVG importer (port/host/namosim_import.cpp): tests/fuzz_corpus/namosim/.
namo_add_fuzzer(namosim_fuzz SOURCES namosim_fuzz.cpp LIBS namo_port_host)

# Run-directory readers of `namo replay` (sim_host/sim/run_dir.cpp):
# tests/fuzz_corpus/run_dir/ (one file per directory, "@@@ NAME" sections).
namo_add_fuzzer(run_dir_fuzz
  SOURCES run_dir_fuzz.cpp ${PROJECT_SOURCE_DIR}/sim_host/sim/run_dir.cpp
  LIBS namo_port_host)
