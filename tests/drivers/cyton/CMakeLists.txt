# Codec tests run everywhere (host and the cross builds under qemu); the client tests talk to the
# bus emulator over a pseudo-terminal and are host-only.
fidseek_add_test(NAME cyton_codec_tests
  SOURCES protocol1_codec_test.cpp protocol1_decoder_test.cpp protocol2_test.cpp
          units_and_errors_test.cpp
  LIBS fidseek_cyton_codec)

if(FIDSEEK_BUILD_SIMULATOR)
  fidseek_add_test(NAME cyton_client_tests
    SOURCES dynamixel_bus_test.cpp protocol2_bus_test.cpp cyton_client_test.cpp
    LIBS fidseek_cyton fidseek_dynamixel_emulator)
endif()
