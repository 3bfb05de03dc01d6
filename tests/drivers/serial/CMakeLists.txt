# Host-only: the pseudo-terminal comes from the simulator's emulator support.
if(FIDSEEK_BUILD_SIMULATOR)
  fidseek_add_test(NAME serial_tests SOURCES serial_port_test.cpp LIBS fidseek_serial fidseek_pty)
endif()
