# Search-point generation (random draws, spiral, discretisation, compensation, retiming, plans).
fidseek_add_test(NAME search_tests SOURCES random_test.cpp LIBS fidseek::algorithms)
