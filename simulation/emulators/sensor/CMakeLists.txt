# The simulator's sensor endpoint (Unix-domain socket server). Shares the record format with the
# driver through the header-only drivers/sensor/sensor_wire_format.hpp; never links fidseek_sensor.
add_library(fidseek_sensor_emulator STATIC sensor_line_server.cpp)
target_include_directories(fidseek_sensor_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_sensor_emulator PRIVATE fidseek::warnings)
