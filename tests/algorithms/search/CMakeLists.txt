# tests/algorithms/search: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
