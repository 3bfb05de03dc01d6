#Reports of firmware run logs on the host(fidseek - sim report) : the log read back, replayed
#through the unchanged mission code, drawn with gnuplot.Reads the firmware's own record and
#configuration formats through its readers(run_record.hpp, config_file.hpp); links no
#transport into anything it runs.
add_library(fidseek_report STATIC
                batch_report.cpp log_replay.cpp run_log_reader.cpp run_report.cpp world_truth.cpp)
    target_include_directories(fidseek_report PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(fidseek_report PUBLIC fidseek_experiment fidseek_firmware_config
                                  fidseek::algorithms PRIVATE fidseek::warnings)
