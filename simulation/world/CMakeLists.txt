# simulation/world: the physics of the simulated world (base motion with error, arm execution,
# collimator optics, sensor response) and the scenario files that configure it. toml++ is used
# by scenario.cpp only, so only that file pays for its compile time.
add_library(fidseek_world STATIC
  arm_motion.cpp
  base_motion.cpp
  collimator.cpp
  cyton_tool_kinematics.cpp
  ramp.cpp
  scenario.cpp
  scenario_ladder.cpp
  sensor_response.cpp
  world.cpp)
add_library(fidseek::world ALIAS fidseek_world)
target_include_directories(fidseek_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_world PUBLIC fidseek::algorithms PRIVATE fidseek::toml fidseek::toml_input fidseek::warnings)
