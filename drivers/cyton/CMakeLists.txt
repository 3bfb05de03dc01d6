# drivers/cyton: the Cyton 1500 arm's Dynamixel bus.
#   fidseek_cyton_codec: protocol 1.0 / 2.0 packets, decoders, MX units, joint calibration;
#                        pure (no I/O, no heap), shared with the bus emulator.
#   fidseek_cyton:       the client over a SerialPort.
add_library(fidseek_cyton_codec STATIC
  status_error.cpp
  mx_units.cpp
  mx2_units.cpp
  protocol1_codec.cpp
  protocol1_decoder.cpp
  protocol2_codec.cpp
  protocol2_decoder.cpp
  joint_calibration.cpp)
target_include_directories(fidseek_cyton_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_cyton_codec PRIVATE fidseek::warnings)

add_library(fidseek_cyton STATIC cyton_config.cpp servo_protocol.cpp cyton_client.cpp)
target_include_directories(fidseek_cyton PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_cyton PUBLIC fidseek_cyton_codec fidseek_serial PRIVATE fidseek::warnings)
target_link_libraries(fidseek_drivers INTERFACE fidseek_cyton)
