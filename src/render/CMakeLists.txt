# render: the raster, the torus's rasterizer and the grid rasterizer for the other surfaces.
donut_layer(render DEPENDS scene SOURCES
  grid_rasterizer.cpp
  raster.cpp
  rasterizer.cpp)
