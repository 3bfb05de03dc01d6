# tests/drivers/pioneer: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
