# fidseek-sim, the simulator's command line (CLI11: subcommands with validated options, help
# text for free, header-only so nothing more to link).
add_executable(fidseek-sim
  main.cpp
  scenario_option.cpp
  command_run.cpp
  command_sweep.cpp
  command_paper.cpp
  command_samples.cpp
  command_serve.cpp
  command_report.cpp
  output_check.cpp)
target_include_directories(fidseek-sim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek-sim PRIVATE fidseek_experiment fidseek_pioneer_emulator
  fidseek_dynamixel_emulator fidseek_sensor_emulator fidseek_sil fidseek_report fidseek_tcp_bridge
  fidseek::cli11 fidseek::warnings)
install(TARGETS fidseek-sim RUNTIME DESTINATION bin)
