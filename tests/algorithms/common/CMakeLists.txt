# What every layer shares: angles (algorithms/common/angle.hpp).
fidseek_add_test(NAME common_tests SOURCES angle_test.cpp LIBS fidseek_algorithms_common)
