# view: curses only. The session, signals, drawing, the interactive loop; it decides
# nothing about the donut. (fault_injection.cpp is compiled into each program, not here.)
donut_layer(view DEPENDS app options ui frame SOURCES
  colours.cpp
  interactive.cpp
  recording.cpp
  screen.cpp
  signals.cpp
  terminal.cpp
  terminal_environment.cpp
  terminfo.cpp)
target_link_libraries(donut_view PRIVATE donut_ncursesw Threads::Threads)
