# Cyton kinematics: FK against hand-computed poses, IK round trips, reach, timing law, planner.
fidseek_add_test(NAME kinematics_tests
  SOURCES
    forward_kinematics_test.cpp
    inverse_kinematics_test.cpp
    reach_test.cpp
    joint_trapezoid_test.cpp
    kinematic_motion_planner_test.cpp
    tilted_ik_test.cpp
  LIBS fidseek::algorithms)
