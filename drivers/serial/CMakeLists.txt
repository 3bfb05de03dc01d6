add_library(fidseek_serial STATIC posix_tty.cpp serial_port.cpp)
target_include_directories(fidseek_serial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_serial PUBLIC PkgConfig::LIBSERIALPORT PRIVATE fidseek::warnings)
target_link_libraries(fidseek_drivers INTERFACE fidseek_serial)
