# Tests of benchmarks are added here with fidseek_add_test().
