# Replay of the committed run log (tests/data/sil_short_stochastic) through the unchanged
# mission: built and run on every architecture, so the same inputs give the same events on
# x86-64, aarch64 and armhf. fidseek-sim replay (host only) is tested on the same folder.
fidseek_add_test(NAME replay_tests
  SOURCES committed_run_replay_test.cpp
  LIBS fidseek_run_replay)
target_compile_definitions(replay_tests PRIVATE FIDSEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(FIDSEEK_BUILD_SIMULATOR)
  # The expected count is the log's own E lines, read here (and again when the log changes).
  set(committed_run ${PROJECT_SOURCE_DIR}/tests/data/sil_short_stochastic)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${committed_run}/events.log)
  file(STRINGS ${committed_run}/events.log committed_events REGEX "^E ")
  list(LENGTH committed_events committed_event_count)
  add_test(NAME fidseek_sim_replay_committed_run COMMAND fidseek-sim replay ${committed_run})
  set_tests_properties(fidseek_sim_replay_committed_run PROPERTIES PASS_REGULAR_EXPRESSION
    "${committed_event_count} events logged, ${committed_event_count} replayed: the same")
endif()
