# The ncurses operator console, linked into the firmware. Everything but console_screen.cpp is
# terminal-free (the view model, the text layout), so tests drive it without a terminal.
add_library(fidseek_console STATIC)
add_library(fidseek::console ALIAS fidseek_console)
target_include_directories(fidseek_console PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_console PUBLIC fidseek::algorithms fidseek::curses PRIVATE fidseek::warnings)
target_sources(fidseek_console PRIVATE
  terminal_info.cpp
  terminal_mode.cpp
  number_text.cpp
  wrap_text.cpp
  fiducial_table.cpp
  survey_text.cpp
  event_text.cpp
  console_model.cpp
  text_grid.cpp
  top_down_view.cpp
  console_layout.cpp
  snapshot_from_mission.cpp
  console_screen.cpp)

# A development aid, not part of the firmware: the console against an ideal robot.
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(fidseek-console-demo demo/console_demo.cpp)
  target_link_libraries(fidseek-console-demo PRIVATE fidseek_console fidseek::warnings)
endif()
