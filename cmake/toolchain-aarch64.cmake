# aarch64 Linux cross build (Debian's g++-aarch64-linux-gnu). Tests run under
# qemu-aarch64 (no binfmt needed). libccd comes from build/deps/aarch64, built
# from Debian's source package by tools/deps/build_libccd.sh.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(NAMO_TARGET "aarch64" CACHE STRING "" FORCE)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64;-L;/usr/aarch64-linux-gnu)

get_filename_component(NAMO_DEPS_PREFIX "${CMAKE_CURRENT_LIST_DIR}/../build/deps/aarch64" ABSOLUTE)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu ${NAMO_DEPS_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Eigen, CLI11 and nlohmann_json are header-only and architecture-independent:
# use the host's packages (NamoDeps.cmake narrows the latter two's include path).
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "")
set(CLI11_DIR /usr/share/cmake/CLI11 CACHE PATH "")
set(nlohmann_json_DIR /usr/share/cmake/nlohmann_json CACHE PATH "")
set(ccd_DIR ${NAMO_DEPS_PREFIX}/lib/ccd CACHE PATH "")
