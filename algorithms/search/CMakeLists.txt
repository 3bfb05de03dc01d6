# Search points: spiral (eq. 1), discretisation and ordering (sec. 2.1.3), velocity compensation
# (eq. 7), iterative retiming (alg. 2), a constant-speed motion-time model and the plan facade.
# The Gaussian sampling of eq. 6 lives in algorithms/common/random.hpp.
fidseek_add_algorithm_library(fidseek_search
  SOURCES constant_speed_motion.cpp search_status.cpp spiral.cpp velocity_compensation.cpp)
