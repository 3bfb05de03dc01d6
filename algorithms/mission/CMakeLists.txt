# algorithms/mission: define its library with fidseek_add_algorithm_library(fidseek_mission SOURCES ...).
