# surface: the surface table, the torus and its pristine cloud, the other surfaces' grids.
donut_layer(surface DEPENDS math SOURCES
  solids.cpp
  surface_table.cpp
  torus.cpp
  tubes.cpp)
