# algorithms/kinematics: define its library with fidseek_add_algorithm_library(fidseek_kinematics SOURCES ...).
