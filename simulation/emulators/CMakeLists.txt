# Device emulators on pseudo-terminals. They use the drivers' pure codecs (bytes <-> messages),
# never the drivers' transports or clients.
add_library(fidseek_emulators STATIC pseudo_terminal.cpp)
add_library(fidseek::emulators ALIAS fidseek_emulators)
target_include_directories(fidseek_emulators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_emulators PUBLIC fidseek::algorithms PRIVATE fidseek::warnings)

# Each emulator adds its sources here (target_sources(fidseek_emulators PRIVATE ...)).
add_subdirectory(pioneer)
add_subdirectory(dynamixel)
add_subdirectory(sensor)
