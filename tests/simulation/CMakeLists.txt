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
