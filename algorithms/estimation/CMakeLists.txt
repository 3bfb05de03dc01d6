# algorithms/estimation: define its library with fidseek_add_algorithm_library(fidseek_estimation SOURCES ...).
