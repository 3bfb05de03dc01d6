# Cyton 1500 kinematics: forward and tool-down inverse kinematics, the reach of algorithm 1 and
# the kinematic motion planner (joint trapezoids) behind the retiming's delta_k.
fidseek_add_algorithm_library(fidseek_kinematics SOURCES
  arm_config.cpp
  forward_kinematics.cpp
  inverse_kinematics.cpp
  joint_trapezoid.cpp
  kinematic_motion_planner.cpp
  reach.cpp)
