# tests/drivers/sensor: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
