# The port contract (interfaces, portable) and its host implementations.
add_library(namo_port STATIC log_sink.cpp)
target_include_directories(namo_port PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_port PUBLIC namo_common namo_perception PRIVATE namo_embedded)

if(NAMO_SIM_HOST)
  # Host implementations: files, replay, scene loading. Exceptions are allowed
  # here (parsers), but never escape into core/. Sources: port/host/*.cpp.
  # Built for the host and for aarch64 Linux; cross builds have neither cairo
  # nor tinyxml2, so drawing (render) and the URDF and namosim SVG readers
  # are left out there.
  file(GLOB NAMO_PORT_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
  if(NOT NAMO_HAVE_CAIRO)
    list(REMOVE_ITEM NAMO_PORT_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/host/render.cpp)
  endif()
  if(NOT NAMO_HAVE_TINYXML2)
    list(REMOVE_ITEM NAMO_PORT_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/host/urdf_chain.cpp
         ${CMAKE_CURRENT_SOURCE_DIR}/host/namosim_import.cpp)
  endif()
  add_library(namo_port_host STATIC ${NAMO_PORT_HOST_SOURCES})
  target_include_directories(namo_port_host PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(namo_port_host PUBLIC namo_port namo_warnings namo_determinism
                        nlohmann_json::nlohmann_json)
  if(NAMO_HAVE_CAIRO)
    target_link_libraries(namo_port_host PUBLIC PkgConfig::CAIRO)
  endif()
  if(NAMO_HAVE_TINYXML2)
    target_link_libraries(namo_port_host PUBLIC tinyxml2::tinyxml2)
  endif()
  # Core libraries the host port needs are linked by the folders that add them.
  get_property(_core GLOBAL PROPERTY NAMO_CORE_LIBRARIES)
  target_link_libraries(namo_port_host PUBLIC ${_core})
endif()
