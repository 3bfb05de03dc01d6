# Hardware drivers: pure codecs (bytes <-> typed messages, no I/O, no heap) and the clients that
# own a transport. Depends on libserialport and the kernel headers, never on the simulator.
add_library(fidseek_drivers STATIC)
add_library(fidseek::drivers ALIAS fidseek_drivers)
target_include_directories(fidseek_drivers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_drivers PUBLIC PkgConfig::LIBSERIALPORT PRIVATE fidseek::warnings)

add_subdirectory(serial)
add_subdirectory(pioneer)
add_subdirectory(cyton)
add_subdirectory(sensor)
