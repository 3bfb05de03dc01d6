add_subdirectory(serial)
add_subdirectory(pioneer)
add_subdirectory(cyton)
add_subdirectory(sensor)
