# colour: the palettes, xterm's colours, SGR sequences (OKLab goes here).
donut_layer(colour DEPENDS  SOURCES
  palette.cpp)
