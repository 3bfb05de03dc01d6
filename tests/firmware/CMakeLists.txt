# The firmware binary answers --version and --help (it runs under qemu in a cross build too).
add_test(NAME "fidseek --version names the linked libraries" COMMAND fidseek --version)
set_tests_properties("fidseek --version names the linked libraries" PROPERTIES
  PASS_REGULAR_EXPRESSION "fidseek ${PROJECT_VERSION}.*ncurses.*libserialport")
add_test(NAME "fidseek --help lists the options" COMMAND fidseek --help)
set_tests_properties("fidseek --help lists the options" PROPERTIES PASS_REGULAR_EXPRESSION "--version")
add_test(NAME "fidseek rejects an unknown argument" COMMAND fidseek --bogus)
set_tests_properties("fidseek rejects an unknown argument" PROPERTIES WILL_FAIL ON)
# --check-config accepts the shipped files and names file:line and key for a bad one.
add_test(NAME "fidseek --check-config accepts the example file"
  COMMAND fidseek --check-config ${PROJECT_SOURCE_DIR}/firmware/fidseek.example.toml)
add_test(NAME "fidseek --check-config accepts the simulator file"
  COMMAND fidseek --check-config ${PROJECT_SOURCE_DIR}/firmware/fidseek.sim.toml)
add_test(NAME "fidseek --check-config rejects a bad file"
  COMMAND fidseek --check-config ${CMAKE_CURRENT_SOURCE_DIR}/bad_baud.toml)
set_tests_properties("fidseek --check-config rejects a bad file" PROPERTIES
  WILL_FAIL ON)

# Pure tests: they run on the host and under qemu in the cross builds.
fidseek_add_test(NAME firmware_tests
  SOURCES config_file_test.cpp cycle_statistics_test.cpp run_log_test.cpp control_cycle_test.cpp
          run_record_grammar_test.cpp run_summary_test.cpp
          console_operator_test.cpp
  LIBS fidseek_firmware_config fidseek_firmware_console fidseek_firmware_core)
target_compile_definitions(firmware_tests PRIVATE FIDSEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The real device bindings against the simulator's emulators (host only).
if(FIDSEEK_BUILD_SIMULATOR)
  fidseek_add_test(NAME firmware_emulator_tests
    SOURCES devices_against_emulators_test.cpp
    LIBS fidseek_firmware_core fidseek_pioneer_emulator fidseek_dynamixel_emulator fidseek_sensor_emulator)
endif()
