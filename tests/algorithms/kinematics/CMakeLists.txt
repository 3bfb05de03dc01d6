# tests/algorithms/kinematics: fidseek_add_test(NAME ... SOURCES ... LIBS ...)
