# Cortex-M7 bare metal (Debian's gcc-arm-none-eabi with picolibc), double
# precision FPU, hard-float ABI: the thumb/v7e-m+dp/hard multilib. Images run
# under qemu-system-arm -M mps2-an500 with semihosting.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(NAMO_TARGET "cortex-m7" CACHE STRING "" FORCE)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)  # no startup code at configure time

set(NAMO_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${NAMO_CPU_FLAGS} --specs=picolibc.specs")
set(CMAKE_CXX_FLAGS_INIT "${NAMO_CPU_FLAGS} --specs=picolibc.specs")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--oslib=semihost -nostartfiles")  # CPU flags and specs come with <FLAGS>
# Debian ships no libstdc++ for arm-none-eabi and the firmware needs none
# (no exceptions, RTTI or heap): link C++ through the C driver.
set(CMAKE_CXX_LINK_EXECUTABLE
    "<CMAKE_C_COMPILER> <FLAGS> <CMAKE_CXX_LINK_FLAGS> <LINK_FLAGS> <OBJECTS> -o <TARGET> <LINK_LIBRARIES>")

get_filename_component(NAMO_DEPS_PREFIX "${CMAKE_CURRENT_LIST_DIR}/../build/deps/cortex-m7" ABSOLUTE)
set(CMAKE_FIND_ROOT_PATH /usr/lib/picolibc/arm-none-eabi ${NAMO_DEPS_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "")
set(ccd_DIR ${NAMO_DEPS_PREFIX}/lib/ccd CACHE PATH "")
