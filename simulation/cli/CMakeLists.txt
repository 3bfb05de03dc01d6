# fidseek-sim, the simulator's command line (CLI11: subcommands with validated options, help
# text for free, header-only so nothing more to link).
add_executable(fidseek-sim
  main.cpp
  scenario_option.cpp
  command_run.cpp
  command_sweep.cpp
  command_paper.cpp
  command_ladder.cpp
  command_tilt.cpp
  command_samples.cpp
  command_serve.cpp
  command_replay.cpp
  command_report.cpp
  output_check.cpp
  sweep_outputs.cpp
  sweep_size.cpp)
target_include_directories(fidseek-sim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek-sim PRIVATE fidseek_experiment fidseek_pioneer_emulator
  fidseek_dynamixel_emulator fidseek_sensor_emulator fidseek_sil fidseek_report fidseek_tcp_bridge
  fidseek::cli11 fidseek::warnings)
# replay reads run folders with the firmware's own config and log readers (fidseek_run_replay):
# the same parsing as on the robot; no device code is called.
target_link_libraries(fidseek-sim PRIVATE fidseek_run_replay)
install(TARGETS fidseek-sim RUNTIME DESTINATION bin)
