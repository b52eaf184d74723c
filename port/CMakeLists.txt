# The port contract (interfaces, portable) and its host implementations.
add_library(namo_port STATIC log_sink.cpp)
target_include_directories(namo_port PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_port PUBLIC namo_common namo_perception PRIVATE namo_embedded)

if(NAMO_HOST_TOOLS)
  # Host implementations: files, replay, scene loading. Exceptions are allowed
  # here (parsers), but never escape into core/. Sources: port/host/*.cpp.
  file(GLOB NAMO_PORT_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
  add_library(namo_port_host STATIC ${NAMO_PORT_HOST_SOURCES})
  target_include_directories(namo_port_host PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(namo_port_host PUBLIC namo_port namo_warnings namo_determinism
                        nlohmann_json::nlohmann_json PkgConfig::CAIRO tinyxml2::tinyxml2)
  # Core libraries the host port needs are linked by the folders that add them.
  get_property(_core GLOBAL PROPERTY NAMO_CORE_LIBRARIES)
  target_link_libraries(namo_port_host PUBLIC ${_core})
endif()
