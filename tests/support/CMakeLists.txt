# The allocation hook must itself be shown to catch an allocation.
fidseek_add_test(NAME support_tests SOURCES allocation_counter_test.cpp)
