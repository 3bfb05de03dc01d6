target_sources(fidseek_drivers PRIVATE serial_port.cpp)
