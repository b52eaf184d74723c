# The heap guard over every core/ library, and a check that it catches `new`.
get_property(_core GLOBAL PROPERTY NAMO_CORE_LIBRARIES)
set(_libs "")
foreach(lib ${_core})
  get_target_property(_type ${lib} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY")
    list(APPEND _libs $<TARGET_FILE:${lib}>)
  endif()
endforeach()
add_test(NAME heap_guard.core
         COMMAND ${PROJECT_SOURCE_DIR}/tools/heap_guard.sh ${CMAKE_NM} ${_libs} $<TARGET_FILE:namo_port>
                 $<TARGET_FILE:namo_firmware_core> $<TARGET_FILE:namo_sim_plant>)
set_tests_properties(heap_guard.core PROPERTIES LABELS "heap;${NAMO_TARGET}")

add_library(heap_guard_bad_fixture STATIC bad_new.cpp)
target_link_libraries(heap_guard_bad_fixture PRIVATE namo_embedded)
add_test(NAME heap_guard.rejects_new
         COMMAND ${PROJECT_SOURCE_DIR}/tools/heap_guard.sh ${CMAKE_NM} $<TARGET_FILE:heap_guard_bad_fixture>)
# Passes only when the guard names operator new (_Znwm / _Znwj on 32-bit) in
# the fixture: a missing library or a crash of the script does not count.
set_tests_properties(heap_guard.rejects_new PROPERTIES
  PASS_REGULAR_EXPRESSION "libheap_guard_bad_fixture.a\\[bad_new.cpp.o\\] references _Znw[mj]"
  LABELS "heap;${NAMO_TARGET}")
