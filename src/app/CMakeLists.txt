# app: the --dump and --benchmark runs.
donut_layer(app DEPENDS options frame SOURCES
  headless.cpp)
