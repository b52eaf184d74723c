# firmware_tables: scene file -> firmware/generated/<name>_scene.hpp.
add_executable(firmware_tables main.cpp)
target_link_libraries(firmware_tables PRIVATE namo_port_host CLI11::CLI11 namo_warnings namo_determinism)

add_custom_target(regen_firmware_tables
  COMMAND firmware_tables --scene data/scenes/figure1_chair.scene.json --name figure1
          --out firmware/generated/figure1_scene.hpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating firmware/generated/figure1_scene.hpp"
  VERBATIM)
