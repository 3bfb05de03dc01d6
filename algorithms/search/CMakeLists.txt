# Sources of algorithms/search are added to fidseek_algorithms here.
