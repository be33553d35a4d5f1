# options: the option table, the command line (CLI11), the config file (toml++).
donut_layer(options DEPENDS input ramps ui SOURCES
  config_file.cpp
  option_details.cpp
  option_readers.cpp
  option_table.cpp
  options.cpp
  value_parsers.cpp)
target_include_directories(donut_options PRIVATE "${DONUT_GENERATED_DIR}")  # version.hpp
target_link_libraries(donut_options PRIVATE CLI11::CLI11 donut_tomlplusplus)
