# Tests mirror core/ (and port/, firmware/, tools/). Each folder with a
# CMakeLists.txt joins the build.
add_library(namo_test_support STATIC support/test_main.cpp support/alloc_counter.cpp)
target_include_directories(namo_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_test_support PUBLIC namo_common GTest::gtest namo_determinism)

file(GLOB _test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _test_dirs)
foreach(dir ${_test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Each header compiles alone: one generated translation unit per header of
# core/ and port/ (the port/host ones on the host only), built with the flags
# of its layer.
file(GLOB_RECURSE _core_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/core/*.hpp ${PROJECT_SOURCE_DIR}/port/*.hpp ${PROJECT_SOURCE_DIR}/firmware/*.hpp
     ${PROJECT_SOURCE_DIR}/sim_host/plant/*.hpp)
list(SORT _core_headers)
set(_embedded_tus "")
set(_host_tus "")
foreach(header ${_core_headers})
  string(MAKE_C_IDENTIFIER ${header} _id)
  set(_tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp)
  file(CONFIGURE OUTPUT ${_tu} CONTENT "#include \"${header}\"  // must compile alone\n")
  if(header MATCHES "^port/host/")
    list(APPEND _host_tus ${_tu})
  else()
    list(APPEND _embedded_tus ${_tu})
  endif()
endforeach()
get_property(_core_libs GLOBAL PROPERTY NAMO_CORE_LIBRARIES)
add_library(namo_header_check OBJECT ${_embedded_tus})
target_include_directories(namo_header_check PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_header_check PRIVATE namo_embedded Eigen3::Eigen ccd ${_core_libs})
if(NAMO_HOST_TOOLS AND _host_tus)
  add_library(namo_header_check_host OBJECT ${_host_tus})
  target_link_libraries(namo_header_check_host PRIVATE namo_port_host namo_warnings)
endif()
