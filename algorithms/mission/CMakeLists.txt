# Sources of algorithms/mission are added to fidseek_algorithms here.
