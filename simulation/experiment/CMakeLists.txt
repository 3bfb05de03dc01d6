# Experiments in the simulated world: one mission, sweeps over methods x speeds x repetitions,
# their statistics and their plain-text outputs.
add_library(fidseek_experiment STATIC
  confidence.cpp
  json_writer.cpp
  method_comparison.cpp
  miss_anatomy.cpp
  miss_reason.cpp
  mission_from_scenario.cpp
  mission_run.cpp
  paper_report.cpp
  report_files.cpp
  results.cpp
  search_belief.cpp
  shard_file.cpp
  statistics.cpp
  sweep.cpp
  tilt_study.cpp)
target_include_directories(fidseek_experiment PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(fidseek_experiment PUBLIC fidseek::world fidseek::algorithms Threads::Threads
  PRIVATE fidseek::warnings)
