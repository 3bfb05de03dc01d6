# Device emulators on pseudo-terminals. They use the drivers' pure codecs (bytes <-> messages),
# never the drivers' transports or clients. Each emulator is its own library
# (fidseek_<device>_emulator) linked into fidseek-sim.
add_library(fidseek_pty STATIC pseudo_terminal.cpp)
target_include_directories(fidseek_pty PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_pty PRIVATE fidseek::warnings)

add_subdirectory(pioneer)
add_subdirectory(dynamixel)
add_subdirectory(sensor)

# TCP in front of a pseudo-terminal (MobileSim's 127.0.0.1:8101 for the ARCOS emulator).
add_library(fidseek_tcp_bridge STATIC tcp_line_bridge.cpp)
target_include_directories(fidseek_tcp_bridge PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(fidseek_tcp_bridge PUBLIC Threads::Threads PRIVATE fidseek::warnings)
