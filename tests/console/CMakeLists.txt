# The operator console without a terminal: view model, text layout, snapshot filling; the
# terminal mode it sets, on a pseudo-terminal.
fidseek_add_test(NAME console_tests
  SOURCES console_keys_test.cpp console_log_test.cpp console_text_test.cpp top_down_view_test.cpp
          survey_text_test.cpp terminal_mode_test.cpp
          console_layout_test.cpp console_allocation_test.cpp snapshot_from_mission_test.cpp
  LIBS fidseek_console)
