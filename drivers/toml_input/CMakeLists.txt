# drivers/toml_input/: the check every TOML text passes before toml++ parses it. Standard library only,
# so both TOML readers (firmware/config_file.cpp, simulation/world/scenario.cpp) can link it
# without either depending on the other.
add_library(fidseek_toml_input STATIC toml_input_check.cpp)
add_library(fidseek::toml_input ALIAS fidseek_toml_input)
target_include_directories(fidseek_toml_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_toml_input PRIVATE fidseek::warnings)
