# Device emulators on pseudo-terminals. They use the drivers' pure codecs (bytes <-> messages),
# never the drivers' transports or clients. Each emulator is its own library
# (fidseek_<device>_emulator) linked into fidseek-sim.
add_library(fidseek_pty STATIC pseudo_terminal.cpp)
target_include_directories(fidseek_pty PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_pty PRIVATE fidseek::warnings)

add_subdirectory(pioneer)
add_subdirectory(dynamixel)
add_subdirectory(sensor)
