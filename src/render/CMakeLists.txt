# render: the raster, the torus's rasterizer (its facing arcs and its shadow pass in files of
# their own), the grid rasterizer for the other surfaces and the triangle rasterizer for meshes.
donut_layer(render DEPENDS scene SOURCES
  facing_arcs.cpp
  grid_rasterizer.cpp
  raster.cpp
  rasterizer.cpp
  shadow_map.cpp
  shadow_pass.cpp
  triangle_rasterizer.cpp)
