add_subdirectory(estimation)
add_subdirectory(search)
add_subdirectory(kinematics)
add_subdirectory(mission)
