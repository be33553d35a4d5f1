# render: the raster, the torus's rasterizer, the grid rasterizer for the other surfaces and
# the triangle rasterizer for meshes.
donut_layer(render DEPENDS scene SOURCES
  grid_rasterizer.cpp
  raster.cpp
  rasterizer.cpp
  shadow_map.cpp
  triangle_rasterizer.cpp)
