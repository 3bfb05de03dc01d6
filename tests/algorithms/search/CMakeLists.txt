# Search-point generation: random draws, spiral, discretisation, compensation, retiming, plans.
fidseek_add_test(NAME search_tests
  SOURCES random_test.cpp spiral_test.cpp grid_discretisation_test.cpp
          velocity_compensation_test.cpp constant_speed_motion_test.cpp
          iterative_retiming_test.cpp search_plan_test.cpp
          belief_grid_test.cpp bayesian_search_test.cpp bayesian_exhaustive_test.cpp
          tilt_search_test.cpp
  LIBS fidseek_search fidseek_estimation)
