# Pioneer ARCOS codec: reference bytes, round trips, resynchronisation, allocation-freedom.
# Runs on the host and in the cross builds (under qemu).
fidseek_add_test(NAME pioneer_codec_tests
  SOURCES arcos_command_test.cpp arcos_decoder_test.cpp standard_sip_test.cpp
          position_unwrapper_test.cpp robot_identity_test.cpp codec_allocation_test.cpp
          codec_test_support.cpp
  LIBS fidseek_pioneer_codec)

