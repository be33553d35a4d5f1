# frame: cells, the composers and how each mode draws, the ANSI frame, snapshots, and the
# frame renderer (model -> raster -> cells).
donut_layer(frame DEPENDS render ramps SOURCES
  ansi_frame.cpp
  blue_noise.cpp
  cell_frame.cpp
  composers.cpp
  frame_renderer.cpp
  level_dither.cpp
  mode_drawing.cpp
  picture.cpp
  screen_plan.cpp
  snapshot.cpp)
