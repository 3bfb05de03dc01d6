# The base's constant-velocity Kalman filter.
fidseek_add_test(NAME estimation_tests SOURCES constant_velocity_filter_test.cpp
  distance_driven_noise_test.cpp LIBS fidseek_estimation)
