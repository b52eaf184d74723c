namo_add_test(firmware_test SOURCES selftest_test.cpp LIBS namo_firmware_core)
# The built-in run of the firmware images (also under qemu on aarch64).
namo_add_test(firmware_builtin_run_test SOURCES builtin_run_test.cpp LIBS namo_firmware_core namo_sim_plant)
