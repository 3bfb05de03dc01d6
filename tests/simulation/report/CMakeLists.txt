# fidseek-sim report against a real SIL run (report_e2e.sh; host only, like tests/e2e): the
# firmware against serve --world, the report's data checked by check_report_data.py.
add_test(NAME e2e_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_e2e.sh)
set_tests_properties(e2e_report PROPERTIES
  ENVIRONMENT "${FIDSEEK_E2E_ENV}"
  TIMEOUT 240
  LABELS e2e
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)

# The reader of run logs and world truth on hand-written logs, and the replay and report of a
# spiral run written with the firmware's record formats (no SIL run).
fidseek_add_test(NAME report_tests SOURCES run_log_reader_test.cpp log_replay_test.cpp
  LIBS fidseek_report)
