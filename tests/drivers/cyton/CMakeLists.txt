# tests/drivers/cyton: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
