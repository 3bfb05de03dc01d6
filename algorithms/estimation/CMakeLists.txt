# Sources of algorithms/estimation are added to fidseek_algorithms here.
