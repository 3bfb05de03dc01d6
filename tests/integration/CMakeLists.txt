# Whole programs against each other: fidseek-sim serve's devices through the real drivers.
fidseek_add_test(NAME integration_tests SOURCES serve_test.cpp LIBS fidseek_pioneer)
target_compile_definitions(integration_tests PRIVATE FIDSEEK_SIM_PATH="$<TARGET_FILE:fidseek-sim>")
add_dependencies(integration_tests fidseek-sim)

fidseek_add_test(NAME mission_world_tests SOURCES zero_noise_mission_test.cpp LIBS fidseek_experiment)
