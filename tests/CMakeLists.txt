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
