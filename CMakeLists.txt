# NAMO planner: allocation-free core, host port, firmware, host simulation.
cmake_minimum_required(VERSION 3.25)
project(namo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# NAMO_TARGET names the platform: host, aarch64 (Linux, tests under qemu-user)
# or cortex-m7 (bare metal, firmware image only). Toolchain files set it.
set(NAMO_TARGET "host" CACHE STRING "host | aarch64 | cortex-m7")
option(NAMO_BUILD_TESTS "Build unit tests" ON)
option(NAMO_SANITIZE "Build with ASan + UBSan (host only)" OFF)
option(NAMO_BUILD_BENCHMARKS "Build the Google Benchmark programs (host only)" ON)

if(NAMO_TARGET STREQUAL "host")
  set(NAMO_HOST_TOOLS ON)   # tools/, benchmarks, drawing, XML readers: host only
else()
  set(NAMO_HOST_TOOLS OFF)
endif()
# The host program `namo` (sim_host/) and the host port (port/host/) also
# build for aarch64 Linux, so that the simulation and `namo replay` run under
# qemu too; there with only the sim and replay subcommands, without drawing
# (cairo) or XML readers (tinyxml2).
if(NAMO_TARGET STREQUAL "host" OR NAMO_TARGET STREQUAL "aarch64")
  set(NAMO_SIM_HOST ON)
else()
  set(NAMO_SIM_HOST OFF)
endif()
if(NAMO_TARGET STREQUAL "cortex-m7")
  set(NAMO_BUILD_TESTS OFF)  # bare metal: the firmware images are the tests
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NamoFlags)
include(NamoDeps)
include(NamoTesting)

add_subdirectory(core)
add_subdirectory(port)
add_subdirectory(firmware)
add_subdirectory(sim_host/plant)
if(NAMO_SIM_HOST)
  add_subdirectory(sim_host)
endif()
if(NAMO_HOST_TOOLS)
  add_subdirectory(tools)
endif()
if(NAMO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
