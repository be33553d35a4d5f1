# colour: the palettes, xterm's colours, SGR sequences (OKLab goes here), the tone curve.
donut_layer(colour DEPENDS  SOURCES
  palette.cpp
  tone.cpp)
