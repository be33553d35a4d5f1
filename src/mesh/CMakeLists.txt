# mesh: triangle meshes, read from model files through Open Asset Import Library (Debian:
# libassimp-dev), centred, fitted and given normals, ready to draw.
donut_layer(mesh DEPENDS text math SOURCES
  mesh.cpp
  mesh_file.cpp)
target_link_libraries(donut_mesh PRIVATE assimp::assimp)
