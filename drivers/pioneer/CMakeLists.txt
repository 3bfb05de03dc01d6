# drivers/pioneer: the Pioneer 3-DX ARCOS protocol.
# fidseek_pioneer_codec: bytes <-> typed messages, no I/O, no heap (also used by the emulator).
add_library(fidseek_pioneer_codec STATIC
  arcos_command.cpp
  arcos_decoder.cpp
  arcos_frame.cpp
  robot_identity.cpp
  standard_sip.cpp)
target_include_directories(fidseek_pioneer_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_pioneer_codec PRIVATE fidseek::warnings)

