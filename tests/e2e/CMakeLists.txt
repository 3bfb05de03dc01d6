# End to end: the real firmware against fidseek-sim serve --world (software in the loop), and
# the pieces of that link in isolation.
#
#   sil_tests          Catch2: calibration, world clock, the world's base and arm behind the
#                      emulators' device seams (simulation/sil)
#   e2e_mission        fidseek --headless --run completes the short mission, both methods,
#                      and leaves a valid run log (mission_e2e.sh)
#   e2e_mission_protocol2  the same, stochastic only, with the arm's servos on protocol 2.0
#                      (serve --dynamixel-protocol 2, [cyton] protocol = 2)
#   e2e_console        the operator console in tmux: a run started with keys, the fiducial
#                      table filling in, the e-stop confirmed by the emulator (console_e2e.sh)
#   e2e_console_latch  the console at 80x24, no key during a run: its clock and table keep up;
#                      SPACE latches the e-stop (motors off at the emulator for 30 s, r
#                      refused), x + y resets it with no motion (console_latch_e2e.sh, ~60 s)
#   e2e_console_recovery the console at 80x24, one session: 3 s idle; a second run away from
#                      the start refused with its reason on screen, then confirmed; p parks the
#                      arm (the servos at 0 rad at the emulator); a sensor held on by serve
#                      (SIGUSR1) shows FAULT with its cause and clears once released
#                      (console_recovery_e2e.sh, ~16 s)
#   e2e_console_over_tube the console at 80x24: a run to its end, then the sensor held on by
#                      serve: over the last run's tube no FAULT, r refused, FAULT once p has
#                      parked the arm; off a tube a FAULT at once (console_over_tube_e2e.sh)
#   e2e_console_over_missed_tube the same with the last tube 10 cm from where the robot's
#                      layout says: the run ends with it missed, and the line on is a FAULT
#                      at once (console_over_tube_e2e.sh, LAST_TUBE=missed)
#   e2e_console_flow_control Ctrl-S during a run at 80x24: a key, not XOFF; the screen and
#                      the run go on (console_flow_control_e2e.sh, ~10 s)
#   e2e_faults         the simulator killed mid-run, then restarted (fault_e2e.sh)
#   e2e_fault_injection garbage, byte loss, delays and pauses on the Pioneer and Dynamixel links
#                      through a pty man-in-the-middle, each fault's outcome and stop time
#                      asserted, the fault table printed (fault_injection_e2e.py, short form;
#                      --full and --repeat N for the long one)
#   e2e_sigkill        fidseek SIGKILLed at 5 random moments, every run folder consistent
#                      (sigkill_e2e.py; --runs N for more)
#
# The scripts take the binaries through $<TARGET_FILE:...>; each keeps its files in its own
# mktemp folder and kills what it started on exit.
fidseek_add_test(NAME sil_tests
  SOURCES servo_calibration_test.cpp world_clock_test.cpp world_base_test.cpp
          world_arm_devices_test.cpp
  LIBS fidseek_sil fidseek_cyton)

set(FIDSEEK_E2E_ENV
  "FIDSEEK=$<TARGET_FILE:fidseek>"
  "FIDSEEK_SIM=$<TARGET_FILE:fidseek-sim>"
  "SCENARIO=${PROJECT_SOURCE_DIR}/simulation/scenarios/short.toml"
  "CONFIG=${CMAKE_CURRENT_SOURCE_DIR}/short.fidseek.toml"
  "LANG=C.UTF-8")
foreach(script mission console console_latch console_recovery console_over_tube
               console_flow_control faults)
  add_test(NAME e2e_${script}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}_e2e.sh)
  set_tests_properties(e2e_${script} PROPERTIES
    ENVIRONMENT "${FIDSEEK_E2E_ENV}"
    TIMEOUT 240
    LABELS e2e
    SKIP_RETURN_CODE 77
    # Real-time runs: they measure nothing useful while sharing two cores with each other.
    RUN_SERIAL TRUE)
endforeach()

# The short mission again with the arm's servos on protocol 2.0 (MX(2.0) firmware), one method:
# the same script, its parameters in the environment.
add_test(NAME e2e_mission_protocol2 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_e2e.sh)
set_tests_properties(e2e_mission_protocol2 PROPERTIES
  ENVIRONMENT "${FIDSEEK_E2E_ENV};DYNAMIXEL_PROTOCOL=2;METHODS=stochastic"
  TIMEOUT 240
  LABELS e2e
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)

# The over-tube script with the last tube misplaced in the robot's layout, so its run ends with
# that tube missed.
add_test(NAME e2e_console_over_missed_tube
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/console_over_tube_e2e.sh)
set_tests_properties(e2e_console_over_missed_tube PROPERTIES
  ENVIRONMENT "${FIDSEEK_E2E_ENV};LAST_TUBE=missed"
  TIMEOUT 240
  LABELS e2e
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)

# e2e_report: fidseek-sim report of a SIL run, same environment (tests/simulation/report).
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/simulation/report ${CMAKE_CURRENT_BINARY_DIR}/report)

foreach(script fault_injection sigkill)
  add_test(NAME e2e_${script}
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script}_e2e.py)
  set_tests_properties(e2e_${script} PROPERTIES
    ENVIRONMENT "${FIDSEEK_E2E_ENV}"
    TIMEOUT 240
    LABELS e2e
    RUN_SERIAL TRUE)
endforeach()

# The run-log checker and the firmware's reader agree on tests/data/run_log_grammar.txt.
add_test(NAME check_run_log_grammar
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_run_log_grammar.py
          ${PROJECT_SOURCE_DIR}/tests/data/run_log_grammar.txt)

# Every short command of the top-level README.md, as written, with the built programs put on
# PATH by toolchain/path.sh as the README says; the long ones are listed with the reason in the
# script (readme_commands_test.py; --list shows the classes).
add_test(NAME readme_commands
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands_test.py ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR})
set_tests_properties(readme_commands PROPERTIES
  TIMEOUT 240
  LABELS e2e
  # Its sweeps use every core.
  RUN_SERIAL TRUE)

# A bare fidseek on a host where nothing is installed: exit 3 (configuration), and the message
# says the missing file is the installed default and how to give one (skipped where one is).
add_test(NAME "fidseek without --config names its default and how to give another"
  COMMAND bash -c "out=$(\"$0\" </dev/null 2>&1); code=$?; grep -q 'cannot read the configuration file' <<<\"$out\" || exit 77; [ $code -eq 3 ] && grep -q 'installed default.*--config FILE, e.g. --config firmware/fidseek.sim.toml' <<<\"$out\""
          $<TARGET_FILE:fidseek>)
set_tests_properties("fidseek without --config names its default and how to give another"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 10)
