# tests/console: fidseek_add_test(NAME console_tests ...)
