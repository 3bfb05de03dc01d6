# The onboard firmware. fidseek_firmware_core is everything the control loop is made of (config
# types, loop body, timing, run log, device bindings); the tests link it with fake devices.
# fidseek_firmware_config is the TOML reader (the only toml++ user, slow to compile).
add_library(fidseek_firmware_core STATIC
  control_cycle.cpp
  control_loop.cpp
  cycle_statistics.cpp
  cyton_arm.cpp
  device_identity.cpp
  loop_clock.cpp
  pioneer_base.cpp
  realtime.cpp
  run_log.cpp
  run_record.cpp
  run_summary.cpp
  stop_signal.cpp)
target_include_directories(fidseek_firmware_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(fidseek_firmware_core PUBLIC fidseek::algorithms fidseek::drivers Threads::Threads PRIVATE fidseek::warnings)

add_library(fidseek_firmware_config STATIC config_file.cpp config_limits.cpp config_source.cpp)
target_link_libraries(fidseek_firmware_config PUBLIC fidseek_firmware_core PRIVATE fidseek::toml fidseek::toml_input fidseek::warnings)

# Replay of a run folder through the unchanged mission (config reader + log reader + mission;
# no device code is called). fidseek-sim replay and tests/replay link it.
add_library(fidseek_run_replay STATIC run_replay.cpp)
target_link_libraries(fidseek_run_replay PUBLIC fidseek_firmware_config fidseek_firmware_core PRIVATE fidseek::warnings)

# The console hookup: the firmware's OperatorConsole over console/'s model and screen.
add_library(fidseek_firmware_console STATIC console_operator.cpp)
target_link_libraries(fidseek_firmware_console PUBLIC fidseek_firmware_core fidseek::console PRIVATE fidseek::warnings)

# The onboard executable. Fully static (FIDSEEK_STATIC) so one file deploys to the robot.
add_executable(fidseek main.cpp command_line.cpp device_paths.cpp robot_run.cpp)
target_include_directories(fidseek PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek PRIVATE fidseek_firmware_config fidseek_firmware_console fidseek_firmware_core fidseek::algorithms fidseek::drivers fidseek::console fidseek::warnings)
if(FIDSEEK_STATIC)
  target_link_options(fidseek PRIVATE -static)
  # libserialport is linked from its .a: pkg-config names the shared one by default.
  set_target_properties(fidseek PROPERTIES LINK_SEARCH_START_STATIC ON LINK_SEARCH_END_STATIC ON)
endif()
# Installed layout: README.md "Deploying to the robot" (unit, udev rules, etc/ copy: toolchain/deploy/).
include(GNUInstallDirs)
target_compile_definitions(fidseek PRIVATE
  FIDSEEK_DEFAULT_CONFIG="${CMAKE_INSTALL_FULL_SYSCONFDIR}/fidseek/fidseek.toml")
install(TARGETS fidseek RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES fidseek.example.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/fidseek)
include(${PROJECT_SOURCE_DIR}/toolchain/deploy/FidseekDeploy.cmake)
