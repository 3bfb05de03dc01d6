# tests/algorithms/estimation: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
