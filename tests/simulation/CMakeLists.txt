# The simulated world's physics and scenario files (host only).
fidseek_add_test(NAME world_tests
  SOURCES
    arm_motion_test.cpp
    base_motion_test.cpp
    collimator_test.cpp
    cyton_world_test.cpp
    scenario_test.cpp
    sensor_response_test.cpp
    world_test.cpp
  LIBS fidseek_world)
target_compile_definitions(world_tests PRIVATE FIDSEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# fidseek-sim's command line: a bad output path is refused before the first mission (1000
# repetitions would take minutes; the test has 20 s) with exit 5 and the option named; a usage
# error exits 2 as in fidseek; serve --link-dir creates a folder that is not there.
add_test(NAME "fidseek-sim refuses an unwritable --csv before any mission"
  COMMAND bash -c "\"$0\" sweep --speeds 1 --repetitions 1000 --csv /nonexistent/x.csv 2>&1 | grep -q -- '--csv /nonexistent/x.csv: cannot write: No such file or directory' && { \"$0\" sweep --speeds 1 --repetitions 1000 --csv /nonexistent/x.csv 2>/dev/null; [ $? -eq 5 ]; }"
          $<TARGET_FILE:fidseek-sim>)
set_tests_properties("fidseek-sim refuses an unwritable --csv before any mission" PROPERTIES
  TIMEOUT 20)
add_test(NAME "fidseek-sim --seed -1 is a usage error, exit 2"
  COMMAND bash -c "\"$0\" run --seed -1 2>/dev/null; [ $? -eq 2 ]" $<TARGET_FILE:fidseek-sim>)
add_test(NAME "fidseek-sim serve --dynamixel-protocol 3 is a usage error, exit 2"
  COMMAND bash -c "\"$0\" serve --dynamixel-protocol 3 2>&1 | grep -q -- '--dynamixel-protocol: 3 not in {1,2}' && { \"$0\" serve --dynamixel-protocol 3 2>/dev/null; [ $? -eq 2 ]; }"
          $<TARGET_FILE:fidseek-sim>)
add_test(NAME "fidseek-sim serve --link-dir creates the folder"
  COMMAND bash -c "d=$(mktemp -d)/a/b; \"$0\" serve --link-dir \"$d\" >/dev/null 2>&1 & p=$!; ok=1; for i in $(seq 50); do [ -L \"$d/pioneer\" ] && [ -L \"$d/cyton\" ] && { ok=0; break; }; sleep 0.1; done; kill $p; wait $p; exit $ok"
          $<TARGET_FILE:fidseek-sim>)
set_tests_properties("fidseek-sim serve --link-dir creates the folder" PROPERTIES TIMEOUT 20)
add_test(NAME "fidseek-sim messages: readable ranges, refused iterations, why nothing was planned"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_messages_test.sh $<TARGET_FILE:fidseek-sim>
          ${PROJECT_SOURCE_DIR})
set_tests_properties("fidseek-sim messages: readable ranges, refused iterations, why nothing was planned"
  PROPERTIES TIMEOUT 30)

# fidseek-sim's experiment code (simulation/experiment) against closed forms: the bayesian
# belief `samples` prints; the reports' t intervals and paired differences, and the 6DOF
# study's tables built from runs of known figures.
fidseek_add_test(NAME experiment_tests SOURCES search_belief_test.cpp confidence_test.cpp
  mission_from_scenario_test.cpp miss_anatomy_test.cpp miss_reason_test.cpp
  LIBS fidseek_experiment)
target_compile_definitions(experiment_tests PRIVATE FIDSEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Under ASan + UBSan (host-debug, -O1) every fidseek-sim process builds the arm's reach and runs
# its missions about 10 times slower (the shard test: 4.6 s against 0.46 s): the bounds below
# scale (as tests/firmware's do). They were set at -O0, ~60 times slower, and are time-outs only.
if(FIDSEEK_SANITIZE)
  set(FIDSEEK_SIM_TEST_TIMEOUT 900)
else()
  set(FIDSEEK_SIM_TEST_TIMEOUT 60)
endif()

# sweep --shard K/N and merge: 3 shards merge byte for byte into the unsharded CSV and summary;
# a killed sweep keeps whole, identical rows; absurd sizes are refused before any mission;
# samples' numbers add up (host-only: bash, python3).
add_test(NAME "fidseek-sim sweep shards merge to the unsharded output"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shards_test.sh $<TARGET_FILE:fidseek-sim>
          ${PROJECT_SOURCE_DIR}/simulation/scenarios/short.toml)
add_test(NAME "fidseek-sim sweep killed keeps its finished rows"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_kill_test.sh $<TARGET_FILE:fidseek-sim>
          ${PROJECT_SOURCE_DIR}/simulation/scenarios/short.toml)
add_test(NAME "fidseek-sim sweep refuses more than 50000 missions before any"
  COMMAND bash -c "out=$(\"$0\" sweep --speeds 1 1.5 2 2.5 3 3.5 4 4.5 5 5.5 6 6.5 7 --repetitions 1000 --csv /nonexistent/x.csv 2>&1); s=$?; [ $s -eq 2 ] && echo \"$out\" | grep -q '52000 missions, about .* --force' && out=$(\"$0\" sweep --speeds 1 2 --repetitions 1000 --csv /nonexistent/x.csv 2>&1); [ $? -eq 5 ] && echo \"$out\" | grep -q 'warning: 8000 missions, about'"
          $<TARGET_FILE:fidseek-sim>)
add_test(NAME "fidseek-sim samples: sample counts and belief masses add up"
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/samples_test.py $<TARGET_FILE:fidseek-sim>
          ${PROJECT_SOURCE_DIR}/simulation/scenarios/short.toml)
set_tests_properties("fidseek-sim sweep shards merge to the unsharded output"
  "fidseek-sim sweep killed keeps its finished rows"
  "fidseek-sim sweep refuses more than 50000 missions before any"
  "fidseek-sim samples: sample counts and belief masses add up" PROPERTIES
  TIMEOUT ${FIDSEEK_SIM_TEST_TIMEOUT})
