// SPDX-License-Identifier: MIT
// Meshes: built from raw geometry (centred, fitted, normals, closed or not) and read from files,
// good ones and bad ones.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "donut/mesh/mesh.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "error_of.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

using testing::error_of;
using testing::TempDir;

std::string model_path(const std::string& name) {
  return std::string(DONUT_SOURCE_DIR) + "/assets/models/" + name;
}

// A cube of side 2 at (10, 20, 30), its faces wound counterclockwise seen from outside (or the
// other way round when `inward`), its eight corners shared.
MeshSource cube(bool inward = false) {
  MeshSource source;
  for (int i = 0; i < 8; ++i) {
    source.positions.push_back({10.0F + ((i & 1) != 0 ? 1.0F : -1.0F),
                                20.0F + ((i & 2) != 0 ? 1.0F : -1.0F),
                                30.0F + ((i & 4) != 0 ? 1.0F : -1.0F)});
  }
  const std::vector<std::array<std::uint32_t, 4>> faces = {
      {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    source.triangles.push_back({f[0], f[1], f[2]});
    source.triangles.push_back({f[0], f[2], f[3]});
  }
  if (inward) {
    for (TriangleIndices& t : source.triangles) {
      std::swap(t[1], t[2]);
    }
  }
  return source;
}

double signed_volume(const Mesh& mesh) {
  double volume = 0.0;
  for (const TriangleIndices& t : mesh.triangles) {
    const auto at = [&](std::uint32_t i) {
      const Vec3f v = mesh.vertices[i];
      return Vec3d{static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
    };
    volume += dot(at(t[0]), cross(at(t[1]), at(t[2]))) / 6.0;
  }
  return volume;
}

TEST(Mesh, CentredOnItsCentroidInTheUnitSphere) {
  const Mesh mesh = build_mesh(cube(), "cube");
  double farthest = 0.0;
  Vec3d sum{};
  for (const Vec3f v : mesh.vertices) {
    farthest = std::max(farthest, static_cast<double>(length(v)));
    sum = sum + Vec3d{static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
  }
  EXPECT_NEAR(farthest, 1.0, 1e-6);
  EXPECT_NEAR(length(sum), 0.0, 1e-5);
}

TEST(Mesh, SmoothNormalsWhereTheSourceHasNone) {
  // An octahedron: at each corner four faces alike, whose mean is the direction out.
  MeshSource source;
  source.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::uint32_t x : {0U, 1U}) {
    for (std::uint32_t y : {2U, 3U}) {
      for (std::uint32_t z : {4U, 5U}) {
        const bool outward = ((x == 0) == (y == 2)) == (z == 4);
        source.triangles.push_back(outward ? TriangleIndices{x, y, z} : TriangleIndices{x, z, y});
      }
    }
  }
  const Mesh mesh = build_mesh(std::move(source), "octahedron");
  ASSERT_EQ(mesh.vertices.size(), 6U);
  EXPECT_TRUE(mesh.closed);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(dot(mesh.normals[i], mesh.vertices[i]), 1.0F, 1e-6F);
  }
}

TEST(Mesh, CornersRepeatedPerTriangleAreSharedForSmoothNormals) {
  MeshSource source = cube();
  MeshSource split;
  for (const TriangleIndices& t : source.triangles) {
    const auto base = static_cast<std::uint32_t>(split.positions.size());
    for (std::uint32_t corner : t) {
      split.positions.push_back(source.positions[corner]);
    }
    split.triangles.push_back({base, base + 1, base + 2});
  }
  const Mesh mesh = build_mesh(std::move(split), "cube");
  EXPECT_EQ(mesh.vertices.size(), 8U);
  EXPECT_TRUE(mesh.closed);
}

TEST(Mesh, TheSourceNormalsAreKeptMadeUnit) {
  MeshSource source = cube();
  source.normals.assign(source.positions.size(), Vec3f{0.0F, 0.0F, 3.0F});
  const Mesh mesh = build_mesh(std::move(source), "cube");
  for (const Vec3f n : mesh.normals) {
    EXPECT_FLOAT_EQ(n.z, 1.0F);  // all up: more agree with the winding than not, none turned
  }
}

TEST(Mesh, AClosedMeshWindsOutward) {
  const Mesh outward = build_mesh(cube(), "cube");
  const Mesh inward = build_mesh(cube(true), "cube");
  EXPECT_TRUE(outward.closed);
  EXPECT_TRUE(inward.closed);
  EXPECT_GT(signed_volume(outward), 0.0);
  EXPECT_GT(signed_volume(inward), 0.0);
}

TEST(Mesh, AMeshWithAHoleOrMixedWindingIsOpen) {
  MeshSource holed = cube();
  holed.triangles.pop_back();
  EXPECT_FALSE(build_mesh(std::move(holed), "cube").closed);
  MeshSource mixed = cube();
  std::swap(mixed.triangles[0][1], mixed.triangles[0][2]);
  EXPECT_FALSE(build_mesh(std::move(mixed), "cube").closed);
}

TEST(Mesh, TrianglesOfZeroAreaAreSkipped) {
  MeshSource source = cube();
  source.triangles.push_back({0, 0, 1});  // a repeated corner
  source.positions.push_back(source.positions[1]);
  source.triangles.push_back({0, 1, 8});  // two corners at one place
  source.positions.push_back({10.0F, 20.0F, 30.0F});
  source.positions.push_back({11.0F, 21.0F, 31.0F});
  source.triangles.push_back({7, 9, 10});  // on one line: (9, 19, 29) to (11, ...)
  const Mesh mesh = build_mesh(std::move(source), "cube");
  EXPECT_EQ(mesh.triangles.size(), 12U);
  EXPECT_TRUE(mesh.closed);
}

TEST(Mesh, VerticesNoTriangleUsesAreDropped) {
  MeshSource source = cube();
  std::vector<Vec3f> positions = {Vec3f{1e6F, 0.0F, 0.0F}};  // first, so every index moves
  positions.insert(positions.end(), source.positions.begin(), source.positions.end());
  source.positions = std::move(positions);
  for (TriangleIndices& t : source.triangles) {
    for (std::uint32_t& corner : t) {
      ++corner;
    }
  }
  source.positions.push_back({0.0F, -1e6F, 0.0F});
  const Mesh mesh = build_mesh(std::move(source), "cube");
  EXPECT_EQ(mesh.vertices.size(), 8U);
  for (const Vec3f v : mesh.vertices) {
    EXPECT_NEAR(length(v), 1.0F, 1e-6F);
  }
}

TEST(Mesh, NothingButZeroAreaIsAnError) {
  MeshSource source;
  source.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  source.triangles = {{0, 1, 2}, {0, 0, 0}};
  EXPECT_EQ(error_of([&] { build_mesh(std::move(source), "line.obj"); }),
            "line.obj: no triangle with any area in it; is it a mesh of lines or points?");
}

TEST(Mesh, CoordinatesThatAreNotNumbersAreAnError) {
  MeshSource source = cube();
  source.positions[3].y = std::nanf("");
  EXPECT_EQ(error_of([&] { build_mesh(std::move(source), "nan.obj"); }),
            "nan.obj: vertex 4 has a coordinate that is not a finite number; the file is broken");
  MeshSource infinite = cube();
  infinite.positions[0].x = INFINITY;
  EXPECT_NE(error_of([&] { build_mesh(std::move(infinite), "inf.obj"); }), "");
}

TEST(Mesh, AnIndexPastTheVerticesIsAnError) {
  MeshSource source = cube();
  source.triangles[2][1] = 99;
  EXPECT_EQ(error_of([&] { build_mesh(std::move(source), "x.obj"); }),
            "x.obj: a triangle names vertex 100 of 8; the file is broken");
}

// The shipped models: each reads, closed, inside the unit sphere.
TEST(MeshFile, TheShippedModelsRead) {
  for (const char* name : {"gem.obj", "rocket.stl", "asteroid.ply"}) {
    SCOPED_TRACE(name);
    const Mesh mesh = load_mesh_file(model_path(name));
    EXPECT_GT(mesh.triangles.size(), 10U);
    EXPECT_TRUE(mesh.closed);
    EXPECT_GT(signed_volume(mesh), 0.0);
    for (const Vec3f v : mesh.vertices) {
      EXPECT_LE(length(v), 1.0F + 1e-5F);
    }
  }
}

TEST(MeshFile, TheGemKeepsItsFacetNormals) {
  const Mesh mesh = load_mesh_file(model_path("gem.obj"));
  for (const TriangleIndices& t : mesh.triangles) {
    const Vec3f a = mesh.vertices[t[0]];
    const Vec3f face = normalized(cross(mesh.vertices[t[1]] - a, mesh.vertices[t[2]] - a));
    for (std::uint32_t corner : t) {
      EXPECT_NEAR(dot(mesh.normals[corner], face), 1.0F, 1e-3F);
    }
  }
}

TEST(MeshFile, TheSameMeshFromEveryFormat) {
  // One tetrahedron written four ways.
  TempDir dir;
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const std::string stl =
      "solid t\n"
      "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 "
      "0\nendloop\nendfacet\n"
      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 "
      "1\nendloop\nendfacet\n"
      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 "
      "0\nendloop\nendfacet\n"
      "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 "
      "1\nendloop\nendfacet\n"
      "endsolid t\n";
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)"
      R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAACAAEAAAABAAMAAAADAAIAAQACAAMA"}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3",)"
      R"("min":[0,0,0],"max":[1,1,1]},{"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}]})";
  for (const auto& [name, text] : {std::pair{"t.obj", obj}, std::pair{"t.ply", ply},
                                   std::pair{"t.stl", stl}, std::pair{"t.gltf", gltf}}) {
    SCOPED_TRACE(name);
    const Mesh mesh = load_mesh_file(dir.write(name, text).string());
    EXPECT_EQ(mesh.triangles.size(), 4U);
    EXPECT_TRUE(mesh.closed);
    if (std::string(name) != "t.stl") {  // no normals: smooth ones, one vertex a corner
      EXPECT_EQ(mesh.vertices.size(), 4U);
    }
    EXPECT_NEAR(signed_volume(mesh), signed_volume(load_mesh_file(dir.write("ref.obj", obj))),
                1e-5);
  }
}

std::string binary_stl(const std::vector<std::array<float, 9>>& triangles, std::uint32_t count) {
  std::string bytes(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    const std::array<float, 3> normal{0, 0, 0};
    bytes.append(reinterpret_cast<const char*>(normal.data()), 12);
    bytes.append(reinterpret_cast<const char*>(t.data()), 36);
    bytes.append(2, '\0');
  }
  return bytes;
}

// The cube wound inward, each triangle's corners their own and given the normal of its face
// (not unit, pointing in), as STL gives them; and the same as corners shared, one normal a face.
// The face numbered `bare` has none (zero).
std::pair<MeshSource, MeshSource> flat_cube(std::size_t bare) {
  const MeshSource shared = cube(true);
  MeshSource corners, faces;
  faces.positions = shared.positions;
  faces.triangles = shared.triangles;
  for (std::size_t i = 0; i < shared.triangles.size(); ++i) {
    const TriangleIndices& t = shared.triangles[i];
    const Vec3f a = shared.positions[t[0]];
    const Vec3f normal =
        i == bare
            ? Vec3f{}
            : 2.0F * normalized(cross(shared.positions[t[1]] - a, shared.positions[t[2]] - a));
    const auto first = static_cast<std::uint32_t>(corners.positions.size());
    for (const std::uint32_t corner : t) {
      corners.positions.push_back(shared.positions[corner]);
      corners.normals.push_back(normal);
    }
    corners.triangles.push_back({first, first + 1, first + 2});
    faces.face_normals.push_back(normal);
  }
  return {std::move(corners), std::move(faces)};
}

TEST(Mesh, FlatFacesMakeTheMeshTheirCornersWould) {
  for (const std::size_t bare : {std::size_t{99}, std::size_t{4}}) {
    SCOPED_TRACE(bare);
    auto [corners, faces] = flat_cube(bare);
    const Mesh expected = build_mesh(std::move(corners), "corners");
    const Mesh mesh = build_mesh(std::move(faces), "faces");
    EXPECT_TRUE(mesh.closed);
    ASSERT_EQ(mesh.triangles.size(), expected.triangles.size());
    EXPECT_EQ(mesh.vertices.size(), 3 * mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(mesh.vertices[mesh.triangles[i][k]], expected.vertices[expected.triangles[i][k]]);
        EXPECT_EQ(mesh.normals[mesh.triangles[i][k]], expected.normals[expected.triangles[i][k]]);
      }
    }
  }
}

TEST(Mesh, AJoinerNumbersPlacesInTheOrderTheyCome) {
  std::vector<Vec3f> places;
  PlaceJoiner joiner(places);
  EXPECT_EQ(joiner.join({1, 2, 3}), 0U);
  EXPECT_EQ(joiner.join({0, 0, 0}), 1U);
  EXPECT_EQ(joiner.join({-0.0F, 0, 0}), 1U);  // the same place as +0
  EXPECT_EQ(joiner.join({1, 2, 3}), 0U);
  for (int i = 0; i < 5000; ++i) {  // past a few growths of the table
    EXPECT_EQ(joiner.join({static_cast<float>(i), 0.5F, 0}), 2U + static_cast<unsigned>(i));
  }
  EXPECT_EQ(joiner.join({4321, 0.5F, 0}), 2U + 4321U);
  EXPECT_EQ(places.size(), 5002U);
}

TEST(MeshFile, AnStlWhoseNormalsAreZeroGetsSmoothOnes) {
  // A tetrahedron, each face with its own three corners and a normal of zero, as many STL
  // writers leave it: no normals, so the corners are joined for smooth ones.
  const std::array<float, 3> o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  const auto face = [](std::array<float, 3> a, std::array<float, 3> b, std::array<float, 3> c) {
    return std::array<float, 9>{a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]};
  };
  TempDir dir;
  const Mesh mesh = load_mesh_file(
      dir.write("zero.stl",
                binary_stl({face(o, y, x), face(o, x, z), face(o, z, y), face(x, y, z)}, 4))
          .string());
  EXPECT_EQ(mesh.vertices.size(), 4U);
  EXPECT_EQ(mesh.triangles.size(), 4U);
  EXPECT_TRUE(mesh.closed);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    // One normal a corner, pointing out of the solid.
    EXPECT_GT(dot(mesh.normals[i], mesh.vertices[i]), 0.0F);
  }
}

TEST(MeshFile, BadFilesSayWhatIsWrong) {
  TempDir dir;
  const auto error = [&](const std::string& name, const std::string& content) {
    return error_of([&] { load_mesh_file(dir.write(name, content).string()); });
  };
  const std::string at = "model file '" + (dir.path() / "x").string();
  EXPECT_EQ(
      error_of([&] { load_mesh_file((dir.path() / "none.obj").string()); }),
      "model file '" + (dir.path() / "none.obj").string() + "': no such file; check the path");
  EXPECT_EQ(error("x.obj", ""), at + ".obj': is empty");
  EXPECT_EQ(error_of([&] { load_mesh_file(dir.path().string()); }),
            "model file '" + dir.path().string() + "': is a directory, not a model file");
  // Bytes that are no model: in one line, ours or the importer's reason.
  std::string junk;
  for (int i = 0; i < 3000; ++i) {
    junk.push_back(static_cast<char>((i * 7919 + 13) % 251));
  }
  EXPECT_EQ(error("x.bin", junk),
            at + ".bin': not in a format the importer knows; OBJ, STL, PLY and glTF are some");
  const std::string refused = error("x.obj", "garbage");
  EXPECT_EQ(refused.rfind(at + ".obj': not a model the importer can read (", 0), 0U) << refused;
  EXPECT_EQ(refused.find('\n'), std::string::npos);
  // Lines or points and no faces, or no faces at all.
  const std::string corners = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(error("x.obj", corners + "l 1 2\nl 2 3\n"),
            at + ".obj': has no triangles (only lines/points); a model needs faces to be drawn");
  EXPECT_EQ(error("x.obj", corners + "p 1\np 2\n"),
            at + ".obj': has no triangles (only lines/points); a model needs faces to be drawn");
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\n";
  EXPECT_EQ(error("x.ply", ply + "end_header\n0 0 0\n1 0 0\n0 1 0\n"),
            at + ".ply': has no triangles (no faces at all); a model needs faces to be drawn");
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer stops at such an allocation rather than throw
  // A header counting more vertices than memory holds (the importer's own words were
  // "std::bad_alloc").
  EXPECT_EQ(error("x.ply",
                  "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                  "property float y\nproperty float z\nend_header\n0 0 0\n"),
            at + ".ply': says it holds more than memory can; simplify the model or fix its "
                 "header's counts");
#endif
  // Cut short where its faces were to be (the importer's triangulation aborted on these).
  EXPECT_EQ(error("x.ply", ply + "element face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n"),
            at + ".ply': a face with no corners; the file is broken");
  EXPECT_EQ(error("x.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"),
            at + ".off': a face with no corners; the file is broken");
  // A binary STL cut short, one whose triangles have no area, one with NaN in it.
  const std::array<float, 9> good{0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::string whole = binary_stl({good, good, good}, 3);
  EXPECT_NE(error("cut.stl", whole.substr(0, whole.size() - 30)), "");
  EXPECT_EQ(error("flat.stl", binary_stl({{0, 0, 0, 1, 1, 1, 2, 2, 2}}, 1)),
            at.substr(0, at.size() - 1) +
                "flat.stl': no triangle with any area in it; is it a mesh of lines or points?");
  const float nan = std::nanf("");
  EXPECT_NE(error("nan.stl", binary_stl({{0, 0, 0, nan, 0, 0, 0, 1, 0}}, 1)).find("not a finite"),
            std::string::npos);
}

// A glTF of the tetrahedron whose buffer is the file `uri`, and that buffer's bytes.
std::string gltf_with_buffer(const std::string& uri) {
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("buffers":[{"byteLength":72,"uri":")" +
         uri +
         R"("}],"bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,)"
         R"("byteLength":24}],"accessors":[{"bufferView":0,"componentType":5126,"count":4,)"
         R"("type":"VEC3","min":[0,0,0],"max":[1,1,1]},{"bufferView":1,"componentType":5123,)"
         R"("count":12,"type":"SCALAR"}]})";
}

std::string tetrahedron_buffer() {
  const std::array<float, 12> corners{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::array<std::uint16_t, 12> indices{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  return std::string(reinterpret_cast<const char*>(corners.data()), sizeof corners) +
         std::string(reinterpret_cast<const char*>(indices.data()), sizeof indices);
}

TEST(MeshFile, OnlyFilesInTheModelsFolderAreRead) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "models" / "parts");
  dir.write("secret.bin", tetrahedron_buffer());
  dir.write("models/parts/tetra.bin", tetrahedron_buffer());
  // Beside the model or below it: read.
  const auto good = dir.write("models/good.gltf", gltf_with_buffer("parts/tetra.bin"));
  EXPECT_EQ(load_mesh_file(good.string()).triangles.size(), 4U);
  // Above it, by a relative or an absolute path: refused, the reference named.
  const auto up = dir.write("models/up.gltf", gltf_with_buffer("../secret.bin"));
  EXPECT_EQ(error_of([&] { load_mesh_file(up.string()); }),
            "model file '" + up.string() +
                "': refers to '../secret.bin', which is outside the model's folder; only files "
                "in it or below it are read");
  const std::string secret = (dir.path() / "secret.bin").string();
  const auto absolute = dir.write("models/absolute.gltf", gltf_with_buffer(secret));
  const std::string refused = error_of([&] { load_mesh_file(absolute.string()); });
  EXPECT_NE(refused.find("secret.bin"), std::string::npos) << refused;  // taken as in the folder
  // Through a link in the folder to a file outside it: refused as well.
  std::filesystem::create_symlink(dir.path() / "secret.bin", dir.path() / "models" / "link.bin");
  const auto linked = dir.write("models/linked.gltf", gltf_with_buffer("link.bin"));
  EXPECT_EQ(error_of([&] { load_mesh_file(linked.string()); }),
            "model file '" + linked.string() +
                "': refers to 'link.bin', which is outside the model's folder; only files in it "
                "or below it are read");
  // Bytes in memory refer to nothing.
  const std::string text = gltf_with_buffer(secret);
  EXPECT_NE(error_of([&] {
              load_mesh_bytes(std::as_bytes(std::span(text.data(), text.size())), "bytes.gltf");
            }).find("bytes.gltf: refers to another file, '"),
            std::string::npos);
}

TEST(MeshFile, LimitsAreCheckedBeforeReading) {
  TempDir dir;
  const auto path = dir.path() / "huge.stl";
  std::filesystem::resize_file(dir.write("huge.stl", "solid"), kMaxModelFileBytes + 1);  // sparse
  EXPECT_EQ(error_of([&] { load_mesh_file(path.string()); }),
            "model file '" + path.string() +
                "': 257 MB, larger than the limit of 256 MB; simplify the model first");
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6000000\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const auto many = dir.write("many.ply", ply);
  EXPECT_EQ(error_of([&] { load_mesh_file(many.string()); }),
            "model file '" + many.string() +
                "': PLY of 6000000 triangles, more than the limit of 5000000; simplify the model "
                "first");
}

}  // namespace
}  // namespace donut
