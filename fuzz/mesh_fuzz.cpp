// SPDX-License-Identifier: MIT
// libFuzzer target: donut::load_mesh_bytes (the importer and build_mesh) on arbitrary bytes,
// then the mesh drawn.
//
// Input: one byte choosing the format hint the importer is given (obj, stl, ply, gltf, glb, off
// or none, byte % 7), then the file's bytes. Besides "no crash, no sanitizer report, no
// exception but InputError", it checks:
// - a refusal's message is one line without control characters, naming the bytes;
// - an accepted mesh has triangles, every index in range, every vertex finite and within the
//   unit sphere, one unit normal per vertex;
// - drawn at a few angles into a small raster, every covered pixel has a finite depth and a
//   light within what the lighting can give.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "donut/math/rotation.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "donut/render/triangle_rasterizer.hpp"
#include "donut/scene/projection.hpp"
#include "donut/text/input_error.hpp"
#include "fuzz_check.hpp"

namespace {

constexpr const char* kHints[] = {"obj", "stl", "ply", "gltf", "glb", "off", ""};

void check_mesh(const donut::Mesh& mesh) {
  DONUT_FUZZ_CHECK(!mesh.triangles.empty());
  DONUT_FUZZ_CHECK(mesh.normals.size() == mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const donut::Vec3f v = mesh.vertices[i];
    DONUT_FUZZ_CHECK(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
    DONUT_FUZZ_CHECK(donut::length(v) <= 1.0F + 1e-3F);
    DONUT_FUZZ_CHECK(std::abs(donut::length(mesh.normals[i]) - 1.0F) < 1e-3F);
  }
  for (const donut::TriangleIndices& t : mesh.triangles) {
    for (std::uint32_t corner : t) {
      DONUT_FUZZ_CHECK(corner < mesh.vertices.size());
    }
  }
}

void check_drawing(const donut::Mesh& mesh) {
  const donut::RasterGeometry geometry{40, 20, 2.0, 1.0, 1.0};
  donut::Raster raster(geometry);
  donut::TriangleRasterizer rasterizer;
  for (const donut::Projection projection :
       {donut::Projection::Perspective, donut::Projection::Orthographic}) {
    const donut::ScreenMapping mapping = donut::fit_to_raster(2.0, projection, geometry);
    for (const double angle : {0.0, 1.3, 2.9}) {
      rasterizer.draw(mesh, 3.0, {angle, 0.7 * angle, 0.3}, {mapping, {0.0, 0.6, -0.8}, 0.2, 0.5},
                      raster);
      for (int y = 0; y < raster.height(); ++y) {
        for (int x = 0; x < raster.width(); ++x) {
          if (raster.covered(x, y)) {
            DONUT_FUZZ_CHECK(std::isfinite(raster.depth(x, y)));
            const float light = raster.illumination(x, y);
            DONUT_FUZZ_CHECK(light >= -1.001F && light <= 1.501F);
          }
        }
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::string name = std::string("fuzz input.") + kHints[data[0] % 7];
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data + 1), size - 1);
  try {
    const donut::Mesh mesh = donut::load_mesh_bytes(bytes, name);
    check_mesh(mesh);
    check_drawing(mesh);
  } catch (const donut::InputError& error) {
    const std::string message = error.what();
    DONUT_FUZZ_CHECK(donut::fuzz::is_one_clean_line(message));
    DONUT_FUZZ_CHECK(message.rfind(name + ": ", 0) == 0);
  }
  return 0;
}
