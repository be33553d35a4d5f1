# ui: the status line, and what the interactive loop keeps with it (the frame rate, the keys'
# answers for a while, the frame log), all with the times given; and the looks.
donut_layer(ui DEPENDS input ramps files SOURCES
  controller.cpp
  looks.cpp
  status_line.cpp)
