# Cyton kinematics: FK against hand-computed poses, IK round trips, reach.
fidseek_add_test(NAME kinematics_tests
  SOURCES
    forward_kinematics_test.cpp
    inverse_kinematics_test.cpp
    reach_test.cpp
  LIBS fidseek::algorithms)
