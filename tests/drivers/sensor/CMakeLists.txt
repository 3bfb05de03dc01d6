# Sensor input tests. sensor_tests needs no emulator and no GPIO chip, so it also runs under
# qemu-aarch64; the round trip against the simulator's sensor endpoint is host-only.
fidseek_add_test(NAME sensor_tests
  SOURCES
    edge_tracker_test.cpp
    gpio_edge_source_test.cpp
    gpio_event_reader_test.cpp
    gpio_line_request_test.cpp
    gpio_sim_test.cpp
    sensor_wire_format_test.cpp
    socket_edge_source_test.cpp
  LIBS fidseek_sensor)

if(FIDSEEK_BUILD_SIMULATOR)
  fidseek_add_test(NAME sensor_emulator_tests
    SOURCES sensor_socket_round_trip_test.cpp
    LIBS fidseek_sensor fidseek_sensor_emulator)
endif()
