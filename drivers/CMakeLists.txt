# Hardware drivers. Each protocol is a pure codec library (bytes <-> typed messages, no I/O, no
# heap: fidseek_<device>_codec, also used by the emulators) plus a client library that owns a
# transport (fidseek_<device>). fidseek::drivers gathers the clients for the firmware.
add_library(fidseek_drivers INTERFACE)
add_library(fidseek::drivers ALIAS fidseek_drivers)

# The check every TOML text passes before toml++ parses it: a pure codec-like boundary in front
# of the library, used by both TOML readers (firmware and simulation may use drivers' codecs).
add_subdirectory(toml_input)
add_subdirectory(serial)
add_subdirectory(pioneer)
add_subdirectory(cyton)
add_subdirectory(sensor)
