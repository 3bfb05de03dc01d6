# Sensor input tests. sensor_tests needs no emulator and no GPIO chip, so it also runs under
# qemu-aarch64.
fidseek_add_test(NAME sensor_tests
  SOURCES
    edge_tracker_test.cpp
    gpio_edge_source_test.cpp
    gpio_event_reader_test.cpp
    gpio_line_request_test.cpp
    sensor_wire_format_test.cpp
    socket_edge_source_test.cpp
  LIBS fidseek_sensor)

