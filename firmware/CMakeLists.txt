# The onboard executable. Fully static (FIDSEEK_STATIC) so one file deploys to the robot.
add_executable(fidseek main.cpp command_line.cpp)
target_include_directories(fidseek PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek PRIVATE fidseek::algorithms fidseek::drivers fidseek::console fidseek::warnings)
if(FIDSEEK_STATIC)
  target_link_options(fidseek PRIVATE -static)
  # libserialport is linked from its .a: pkg-config names the shared one by default.
  set_target_properties(fidseek PROPERTIES LINK_SEARCH_START_STATIC ON LINK_SEARCH_END_STATIC ON)
endif()
install(TARGETS fidseek RUNTIME DESTINATION bin)
