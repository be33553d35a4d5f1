// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "donut/math/angles.hpp"
#include "donut/mesh/mesh.hpp"
#include "donut/render/raster.hpp"
#include "donut/scene/scene.hpp"

namespace donut {

// Draws a triangle mesh into the raster the torus is drawn into, with the same depth (along the
// view axis) and the same light in each pixel: the nearest triangle wins, and the normal,
// interpolated from the corners' (perspective-correct) and made unit, is lit as the rasterizer
// lights the torus's. A pixel is covered when its centre is inside a triangle (edges included).
// A closed mesh skips the faces seen from behind; an open one shows both sides, each lit as
// seen. It draws over what the raster holds (another shape, during a change of shape): clear it
// first for the mesh alone. The corners are kept between frames, so drawing allocates only for a
// new mesh.
class TriangleRasterizer {
 public:
  // The mesh scaled by `scale` (its unit sphere to a sphere that radius), then turned by T.
  void draw(const Mesh& mesh, double scale, const EulerAngles& angles, const Scene& scene,
            Raster& raster);

  // A corner projected, with what the pixels inside interpolate, each over its depth in
  // perspective (q is 1 / depth then, 1 in orthographic): q, depth q and the normal times q.
  struct Corner {
    float x, y;
    float q, depth_q;
    Vec3f normal_q;
  };

 private:
  std::vector<Corner> corners_;
};

}  // namespace donut
