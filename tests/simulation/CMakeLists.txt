# Tests of simulation are added here with fidseek_add_test().
