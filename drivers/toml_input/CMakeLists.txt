# drivers/toml_input/: what both TOML readers (firmware/config_file.cpp,
# simulation/world/scenario.cpp) share, so that neither depends on the other: the check every
# TOML text passes before toml++ parses it (toml_input_check.cpp, standard library only) and the
# table reader they read the parsed tables with (table_reader.cpp, the only other toml++ user).
add_library(fidseek_toml_input STATIC toml_input_check.cpp table_reader.cpp)
add_library(fidseek::toml_input ALIAS fidseek_toml_input)
target_include_directories(fidseek_toml_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_toml_input PUBLIC fidseek::toml PRIVATE fidseek::warnings)
