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
