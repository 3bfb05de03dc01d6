# The ncurses operator console, linked into the firmware.
add_library(fidseek_console STATIC)
add_library(fidseek::console ALIAS fidseek_console)
target_include_directories(fidseek_console PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_console PUBLIC fidseek::algorithms fidseek::curses PRIVATE fidseek::warnings)
target_sources(fidseek_console PRIVATE terminal_info.cpp)
