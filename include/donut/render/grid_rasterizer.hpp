// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "donut/math/angles.hpp"
#include "donut/render/raster.hpp"
#include "donut/scene/scene.hpp"
#include "donut/surface/surface_grid.hpp"

namespace donut {

// Draws any surface's grid (surface_grid.hpp) turned by T(angles), over what the raster holds:
// each sample turned, projected, depth-tested (the nearest wins) and lit as Rasterizer lights the
// torus. `cull_back_faces` skips samples facing away, which only a closed, orientable surface
// may do (its front hides them); otherwise a sample facing away is lit on the side the viewer
// sees, its normal turned towards the viewer, for one-sided and self-crossing surfaces.
// Blocks of samples go through a branch-free pass into scratch space kept between frames, so
// drawing does not allocate once warmed up.
class GridRasterizer {
 public:
  void draw(const SurfaceGrid& grid, bool cull_back_faces, const EulerAngles& angles,
            const Scene& scene, Raster& raster);

 private:
  template <bool kPerspective, bool kShaded, bool kCull>
  void draw_blocks(const SurfaceGrid& grid, const EulerAngles& angles, const Scene& scene,
                   Raster& raster);

  std::vector<float> depth_;
  std::vector<float> illumination_;
  std::vector<std::int32_t> pixel_;
};

}  // namespace donut
