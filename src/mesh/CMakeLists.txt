# mesh: triangle meshes, read from model files through Open Asset Import Library (Debian:
# libassimp-dev), centred, fitted and given normals, ready to draw. The library is loaded when a
# model is read (donut_assimp in the top CMakeLists.txt), not linked.
donut_layer(mesh DEPENDS text math SOURCES
  mesh.cpp
  mesh_file.cpp
  model_files.cpp)
target_link_libraries(donut_mesh PRIVATE donut_assimp)
