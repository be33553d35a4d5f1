# ramps: the luminance ramps and where ramp files are found.
donut_layer(ramps DEPENDS files SOURCES
  ramp.cpp
  ramp_search.cpp)
target_include_directories(donut_ramps PRIVATE "${DONUT_GENERATED_DIR}")  # install_paths.hpp
