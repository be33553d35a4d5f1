# ui: the status line, the help's layout and the looks.
donut_layer(ui DEPENDS input ramps SOURCES
  looks.cpp
  status_line.cpp)
