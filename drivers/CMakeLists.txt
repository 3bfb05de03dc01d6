# Hardware drivers. Each protocol is a pure codec library (bytes <-> typed messages, no I/O, no
# heap: fidseek_<device>_codec, also used by the emulators) plus a client library that owns a
# transport (fidseek_<device>). fidseek::drivers gathers the clients for the firmware.
add_library(fidseek_drivers INTERFACE)
add_library(fidseek::drivers ALIAS fidseek_drivers)

add_subdirectory(serial)
add_subdirectory(pioneer)
add_subdirectory(cyton)
add_subdirectory(sensor)
