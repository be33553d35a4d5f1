# files: output files, text files, the asciicast writer, PNG encoding (write_all and the owned
# descriptor go here).
donut_layer(files DEPENDS text SOURCES
  asciicast.cpp
  output_file.cpp
  png.cpp
  text_file.cpp
  write_all.cpp)
target_link_libraries(donut_files PRIVATE nlohmann_json::nlohmann_json)
find_package(PNG REQUIRED)  # Debian: libpng-dev
target_link_libraries(donut_files PRIVATE PNG::PNG)
