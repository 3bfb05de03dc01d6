fidseek_add_test(NAME mission_tests SOURCES mission_test.cpp LIBS fidseek::algorithms)
