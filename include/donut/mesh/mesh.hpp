// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "donut/math/vec3.hpp"

namespace donut {

using TriangleIndices = std::array<std::uint32_t, 3>;

// A triangle mesh ready to draw: centred on its centroid and scaled so that its bounding sphere
// there is the unit sphere (the renderer scales it to the torus's bounding radius), one unit
// normal per vertex, triangles as index triples, none of zero area.
struct Mesh {
  std::vector<Vec3f> vertices;
  std::vector<Vec3f> normals;
  std::vector<TriangleIndices> triangles;
  // Every edge is shared by exactly two triangles that run it opposite ways, and the triangles
  // wind counterclockwise seen from outside: faces seen from behind can be skipped. An open or
  // one-sided mesh is drawn lit on both sides instead.
  bool closed = false;
};

// Geometry as a file gives it, in its own units and place.
struct MeshSource {
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;  // empty, or one per position (zero where it has none)
  std::vector<TriangleIndices> triangles;
  // Empty, or one per triangle for flat faces as STL has them: the normal of all three corners
  // (zero where it has none), which are then each their own vertex in the mesh, whatever
  // positions they share here. With these, `normals` is empty.
  std::vector<Vec3f> face_normals;
};

// Numbers positions by place as they come, appending each new place to `positions` (empty at
// first): the corners
// a file repeats for every triangle it is in (STL, the importer's OBJ) joined while they are
// copied, so that they are never all held at once. Its table grows with the places, not the
// corners.
class PlaceJoiner {
 public:
  explicit PlaceJoiner(std::vector<Vec3f>& positions) : positions_(positions) {}
  std::uint32_t join(Vec3f p);  // the number of p's place (a coordinate NaN is a place of its own)

 private:
  void grow();
  std::vector<Vec3f>& positions_;
  std::vector<std::uint32_t> table_;  // numbers of places, by their hash; empty slots all ones
};

// Builds the mesh from `source`, whose storage it takes. Triangles of zero area are skipped;
// normals the source lacks are computed, smooth across shared vertices (area-weighted). Throws
// InputError naming `name` for coordinates that are not finite numbers, an index past the
// vertices, or no triangle with any area.
Mesh build_mesh(MeshSource&& source, std::string_view name);

}  // namespace donut
