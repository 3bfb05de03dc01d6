# Tests of drivers are added here with fidseek_add_test().
