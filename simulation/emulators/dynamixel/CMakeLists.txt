# simulation/emulators/dynamixel: the Cyton's Dynamixel bus on a pseudo-terminal. Links the pure
# codec and the pseudo-terminal only (never the serial transport or the client).
find_package(Threads REQUIRED)
add_library(fidseek_dynamixel_emulator STATIC mx_servo.cpp mx2_registers.cpp dynamixel_bus.cpp
  protocol2_bus.cpp servo_bus.cpp dynamixel_emulator.cpp)
target_include_directories(fidseek_dynamixel_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_dynamixel_emulator
  PUBLIC fidseek_cyton_codec fidseek_pty Threads::Threads PRIVATE fidseek::warnings)
