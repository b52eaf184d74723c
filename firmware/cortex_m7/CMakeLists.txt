# Cortex-M7 image: namo_firmware.elf for qemu-system-arm -M mps2-an500.
add_executable(namo_firmware main.cpp startup.c)
set_target_properties(namo_firmware PROPERTIES SUFFIX ".elf")
target_link_libraries(namo_firmware PRIVATE namo_firmware_core namo_sim_plant namo_embedded)
target_link_options(namo_firmware PRIVATE
  -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld -Wl,--gc-sections
  -Wl,-Map=${CMAKE_BINARY_DIR}/bin/namo_firmware.map)
set_property(TARGET namo_firmware APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
