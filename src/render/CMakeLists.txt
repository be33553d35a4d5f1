# render: the raster, the rasterizer that draws the cloud into it, and the one for meshes.
donut_layer(render DEPENDS scene SOURCES
  raster.cpp
  rasterizer.cpp
  triangle_rasterizer.cpp)
