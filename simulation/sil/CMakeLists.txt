# simulation/sil: software in the loop. The simulated world (simulation/world) behind the device
# emulators (simulation/emulators), in real time, for the unchanged firmware: fidseek-sim
# serve --world. Links the drivers' codecs through the emulators, never their transports.
find_package(Threads REQUIRED)
add_library(fidseek_sil STATIC
  servo_calibration.cpp
  world_link.cpp
  world_joint_servo.cpp
  world_arm_devices.cpp
  world_arm_bus.cpp
  simulated_robot.cpp
  serve_status.cpp)
target_include_directories(fidseek_sil PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_sil
  PUBLIC fidseek_world fidseek_pioneer_emulator fidseek_dynamixel_emulator
         fidseek_sensor_emulator Threads::Threads
  PRIVATE fidseek::warnings)
