# Algorithm 1 as a time-stepped state machine, shared by the firmware and the simulator.
fidseek_add_algorithm_library(fidseek_mission
  SOURCES fiducial_search_mission.cpp mission_names.cpp
  DEPENDS fidseek_estimation fidseek_search fidseek_kinematics)
