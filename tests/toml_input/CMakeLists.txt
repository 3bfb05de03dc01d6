# The TOML boundary (drivers/toml_input/) and both readers behind it.
fidseek_add_test(NAME toml_input_tests
  SOURCES toml_input_check_test.cpp config_boundary_test.cpp table_reader_test.cpp
  LIBS fidseek::toml_input fidseek_firmware_config)
target_compile_definitions(toml_input_tests PRIVATE FIDSEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
