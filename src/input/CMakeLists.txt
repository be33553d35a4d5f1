# input: the event decoder, the actions and the key table that binds them.
donut_layer(input DEPENDS scene text SOURCES
  input.cpp
  actions.cpp
  keys.cpp)
