# scene: the camera, the light, how many samples a screen needs, what a mode means for
# sampling (pixels a cell, sample limit), and the model, through which alone time moves.
donut_layer(scene DEPENDS surface mesh colour SOURCES
  lighting.cpp
  model.cpp
  projection.cpp
  render_mode.cpp
  sampling.cpp
  speed.cpp
  tour.cpp)
