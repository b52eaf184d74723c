# Compiler flags shared by every target. Determinism first: the same source
# must give the same bits on x86-64, aarch64 and Cortex-M7, so contraction into
# fused multiply-adds is off and Eigen's SIMD paths (which call fused
# intrinsics directly) are disabled everywhere, the host included.

add_library(namo_determinism INTERFACE)
target_compile_options(namo_determinism INTERFACE -ffp-contract=off -fno-fast-math)
target_compile_definitions(namo_determinism INTERFACE
  EIGEN_DONT_VECTORIZE
  EIGEN_MPL2_ONLY
  EIGEN_NO_MALLOC)         # Eigen asserts on any dynamic allocation

# The limits profile (core/common/limits.hpp): capacities for a board with
# about 512 KiB of RAM. On by default for the Cortex-M7 image; public like
# the flags above, since every translation unit must see the same sizes.
if(NAMO_TARGET STREQUAL "cortex-m7")
  set(_embedded_default ON)
else()
  set(_embedded_default OFF)
endif()
option(NAMO_LIMITS_EMBEDDED "Size core/ capacities for a 512 KiB board" ${_embedded_default})
if(NAMO_LIMITS_EMBEDDED)
  target_compile_definitions(namo_determinism INTERFACE NAMO_LIMITS_EMBEDDED)
endif()

# Project code (core, port, firmware, sim_host, tests): warnings are errors.
add_library(namo_warnings INTERFACE)
target_compile_options(namo_warnings INTERFACE -Wall -Wextra -Werror -Wshadow
  -Wno-psabi     # aarch64 GCC notes ABI changes of old releases; not ours
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string
  # at -O3 (GCC bug 105329); host code uses std::string.

# core/ and firmware/: no exceptions, no RTTI, no thread-safe statics (they
# pull in __cxa_guard_* and a lock); sections so the linker drops the unused.
add_library(namo_embedded INTERFACE)
target_compile_options(namo_embedded INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  -ffunction-sections -fdata-sections)
target_link_libraries(namo_embedded INTERFACE namo_determinism namo_warnings)

if(NAMO_SANITIZE)
  # vptr checks need RTTI, which core and firmware are built without.
  # -O1 -g1 (after the build type's -O2 -g, so they win): ASan's usual
  # level, with line tables for the reports; full debug info of the Eigen
  # templates under both sanitizers tripled the build time, which CI's
  # 30 minutes on 2 cores cannot afford.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(NAMO_SANITIZED=1)
endif()

# namo_core_library(NAME SOURCES... DEPS...): one core/ concern as a static
# library with the embedded flags. Headers sit beside their sources and are
# included from the repository root: #include "core/<concern>/x.hpp".
function(namo_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    # Embedded flags stay private: host code linking core may use exceptions.
    # The determinism flags are public: Eigen's layout depends on them.
    target_link_libraries(${name} PRIVATE namo_embedded PUBLIC namo_determinism ${ARG_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE namo_determinism ${ARG_DEPS})
  endif()
  set_property(GLOBAL APPEND PROPERTY NAMO_CORE_LIBRARIES ${name})
endfunction()
