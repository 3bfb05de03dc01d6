# The photoelectric sensor input: edges from a GPIO line (Linux GPIO character device, v2 uAPI)
# or from the simulator's Unix socket, behind one EdgeSource interface. Kernel headers and the
# standard library only. The wire format of the socket (sensor_wire_format.hpp) and the edge type
# (sensor_edge.hpp) are header-only so the sensor emulator uses them without linking this library.
add_library(fidseek_sensor STATIC
  edge_tracker.cpp
  gpio_edge_source.cpp
  gpio_event_reader.cpp
  gpio_line_request.cpp
  sensor_input.cpp
  socket_edge_source.cpp)
target_include_directories(fidseek_sensor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_sensor PRIVATE fidseek::warnings)
target_link_libraries(fidseek_drivers INTERFACE fidseek_sensor)
