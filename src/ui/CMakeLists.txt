# ui: the status line and the help's layout.
donut_layer(ui DEPENDS input ramps SOURCES
  status_line.cpp)
