# The base's constant-velocity Kalman filter (paper eq. 2-5).
fidseek_add_algorithm_library(fidseek_estimation SOURCES constant_velocity_filter.cpp)
