# render: the raster and the rasterizer that draws the cloud into it.
donut_layer(render DEPENDS scene SOURCES
  raster.cpp
  rasterizer.cpp
  shadow_map.cpp)
