# One static library per concern; dependencies point one way:
#   common <- geometry <- perception, search <- planner <- exec
#   common <- control, locomotion (geometry) <- exec
# Nothing here depends on port/. A concern's folder joins the build once it
# has a CMakeLists.txt.
foreach(concern common geometry perception search planner locomotion control exec)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/CMakeLists.txt)
    add_subdirectory(${concern})
  endif()
endforeach()
