# math: vectors, Euler angles, rotation.
donut_layer(math DEPENDS  SOURCES
  angles.cpp
  rotation.cpp)
