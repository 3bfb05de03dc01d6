# Cyton 1500 kinematics: forward and tool-down inverse kinematics.
fidseek_add_algorithm_library(fidseek_kinematics SOURCES
  arm_config.cpp
  forward_kinematics.cpp
  inverse_kinematics.cpp)
