# Cyton 1500 kinematics: forward and tool-down inverse kinematics, and the reach of algorithm 1.
fidseek_add_algorithm_library(fidseek_kinematics SOURCES
  arm_config.cpp
  forward_kinematics.cpp
  inverse_kinematics.cpp
  reach.cpp)
