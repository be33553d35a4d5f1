# surface: the torus and its pristine cloud (the next surfaces go here).
donut_layer(surface DEPENDS math SOURCES
  torus.cpp
  tubes.cpp)
