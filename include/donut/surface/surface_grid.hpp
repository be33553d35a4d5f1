// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "donut/math/vec3.hpp"

namespace donut {

// A surface sampled once on a u x v grid of its two parameters: each sample's point and unit
// normal, u-major (sample (i, j) at index i * v_count + j). Never touched by rotation.
struct SurfaceGrid {
  int u_count = 0;
  int v_count = 0;
  std::vector<Vec3d> points;
  std::vector<Vec3d> normals;  // unit; on a one-sided surface, either side
  // Set anew, unique in the process, by whoever builds the grid, each time it does: a renderer
  // may keep what it makes of the samples for as long as the revision is the same. 0, as built,
  // promises nothing (the renderer makes it again on every draw).
  std::uint64_t revision = 0;
};

// A revision no grid has had before in this process.
inline std::uint64_t new_grid_revision() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

// What sampling needs to know of a surface at given parameters, in model units.
struct SurfaceExtent {
  double bounding_radius = 0.0;  // about the origin; the fit uses it
  double u_length = 0.0;         // the longest line of constant v (u running over its range)
  double v_length = 0.0;         // the longest line of constant u
};

}  // namespace donut
