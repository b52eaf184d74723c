# Third-party dependencies, all from Debian's packages. Host builds use the
# installed libraries; cross builds use libccd built from Debian's source
# package by tools/deps/build_libccd.sh into build/deps/<target> (see README).

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Debian's ccd config calls itself 2.0 although the package is 2.1: ask for no
# version. The target is plain `ccd`. Double precision is required.
find_package(ccd REQUIRED CONFIG)
if(NOT TARGET ccd)
  message(FATAL_ERROR "libccd found but it exports no target 'ccd'")
endif()
get_target_property(_ccd_inc ccd INTERFACE_INCLUDE_DIRECTORIES)
if(NOT _ccd_inc)
  set(_ccd_inc ${CCD_INCLUDE_DIRS})
endif()
find_file(NAMO_CCD_CONFIG_H ccd/config.h PATHS ${_ccd_inc} NO_DEFAULT_PATH)
if(NAMO_CCD_CONFIG_H)
  file(STRINGS ${NAMO_CCD_CONFIG_H} _ccd_double REGEX "#define CCD_DOUBLE")
  if(NOT _ccd_double)
    message(FATAL_ERROR "libccd at ${NAMO_CCD_CONFIG_H} is single precision; "
                        "the project needs CCD_DOUBLE")
  endif()
endif()

if(NAMO_BUILD_TESTS)
  if(NAMO_TARGET STREQUAL "host")
    find_package(GTest REQUIRED)
  else()
    # Debian's libgtest is amd64 only: build it from its source for the target.
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
    add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
    # googletest 1.12 defines the GTest:: aliases itself.
  endif()
  include(GoogleTest)
endif()

if(NAMO_SIM_HOST)
  # Header-only and architecture-independent (Debian "all" packages): cross
  # builds use the host's copies (the toolchain file names their configs).
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3.11 REQUIRED)
  if(CMAKE_CROSSCOMPILING)
    # Their configs put /usr/include on the include path, which would place
    # the build machine's C library headers ahead of the target's: expose
    # only their own folders, through links in the build tree.
    set(_host_headers ${CMAKE_BINARY_DIR}/host-headers)
    file(MAKE_DIRECTORY ${_host_headers})
    foreach(_dir CLI nlohmann)
      if(NOT IS_DIRECTORY /usr/include/${_dir})
        message(FATAL_ERROR "/usr/include/${_dir} missing (tools/setup.sh host)")
      endif()
      file(CREATE_LINK /usr/include/${_dir} ${_host_headers}/${_dir} SYMBOLIC)
    endforeach()
    set_target_properties(CLI11::CLI11 nlohmann_json::nlohmann_json PROPERTIES
                          INTERFACE_INCLUDE_DIRECTORIES ${_host_headers})
  endif()
endif()
# Drawing (cairo) and XML reading (tinyxml2: URDF, namosim SVG) are host
# only: the aarch64 builds of port/host and `namo` leave them out (`namo sim`
# there says it writes no pictures).
if(NAMO_HOST_TOOLS)
  find_package(benchmark REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  # URDF reading (port/host/urdf_chain.cpp) for the chain generator and CLI.
  find_package(tinyxml2 REQUIRED CONFIG)
  set(NAMO_HAVE_CAIRO ON)
  set(NAMO_HAVE_TINYXML2 ON)
  # Physics (`namo sim --plant mujoco`, sim_host/mujoco) and its off-screen
  # pictures: MuJoCo 2.2 (libmujoco-dev) and Mesa's OSMesa (libosmesa6-dev).
  find_package(mujoco 2.2 REQUIRED CONFIG)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  set(NAMO_HAVE_MUJOCO ON)
else()
  set(NAMO_HAVE_CAIRO OFF)
  set(NAMO_HAVE_TINYXML2 OFF)
  set(NAMO_HAVE_MUJOCO OFF)
endif()
