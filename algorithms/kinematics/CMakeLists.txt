# Sources of algorithms/kinematics are added to fidseek_algorithms here.
