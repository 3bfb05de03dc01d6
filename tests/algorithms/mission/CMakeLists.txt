# tests/algorithms/mission: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
