# Tests of algorithms are added here with fidseek_add_test().
