# simulation/emulators/pioneer: an ARCOS controller on a pseudo-terminal (protocol) driving a
# BaseModel (physics; UnicycleBase here, the simulated world later). Links the pure codec and the
# pseudo-terminal only, never the serial transport or the client.
add_library(fidseek_pioneer_emulator STATIC arcos_emulator.cpp p3dx_controller_config.cpp sonar_ring.cpp
  unicycle_base.cpp)
target_include_directories(fidseek_pioneer_emulator PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(fidseek_pioneer_emulator
  PUBLIC fidseek_pioneer_codec fidseek_pty Threads::Threads
  PRIVATE fidseek::warnings)
