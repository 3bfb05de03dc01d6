# simulation/world: the physics of the simulated world (base motion with error, arm execution,
# collimator optics, sensor response).
add_library(fidseek_world STATIC
  arm_motion.cpp
  base_motion.cpp
  collimator.cpp
  ramp.cpp
  sensor_response.cpp
  world.cpp)
add_library(fidseek::world ALIAS fidseek_world)
target_include_directories(fidseek_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_world PUBLIC fidseek::algorithms PRIVATE fidseek::warnings)
