# input: the event decoder, the key table and its actions.
donut_layer(input DEPENDS scene text SOURCES
  input.cpp
  keys.cpp)
