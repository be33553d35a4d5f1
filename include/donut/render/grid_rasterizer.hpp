// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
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
// Blocks of samples go through a branch-free pass (built for AVX2 too, as the torus's) into
// scratch space kept between frames, so drawing does not allocate once warmed up. The pass
// reads the samples in float, a row per coordinate, copied from the grid once for each revision
// of it (SurfaceGrid::revision; a grid of revision 0 is copied on every draw).
class GridRasterizer {
 public:
  void draw(const SurfaceGrid& grid, bool cull_back_faces, const EulerAngles& angles,
            const Scene& scene, Raster& raster);

  // The grid's samples in float, as the pass reads them: x, y, z of the points, then of the
  // normals, each row `stride` long (padded to whole blocks).
  // With them, for culling, what each group of eight faces (kept in the same pass).
  struct Samples {
    std::uint64_t revision = 0;
    std::size_t count = 0;
    std::size_t stride = 0;
    std::vector<float> rows;
    const float* row(std::size_t k) const { return rows.data() + k * stride; }
    // The normals of a group lie within an angle of `axis` (its cosine and sine given), and each
    // sample's n . p is at least `least_np`: enough to know, a frame at a time, that the whole
    // group faces away.
    struct Cone {
      Vec3d axis;
      double cos_spread, sin_spread;
      double least_np;
    };
    std::vector<Cone> cones;
    double reach = 0.0;  // the furthest sample from the origin
  };

 private:
  const Samples& samples_of(const SurfaceGrid& grid);
  template <bool kPerspective, bool kShaded, bool kCull>
  void draw_blocks(const Samples& samples, const EulerAngles& angles, const Scene& scene,
                   Raster& raster);

  // The last two grids drawn: a change of shape draws two each frame.
  std::array<Samples, 2> samples_;
  std::size_t next_ = 0;
  std::vector<float> depth_;
  std::vector<float> illumination_;
  std::vector<std::int32_t> pixel_;
};

}  // namespace donut
