// SPDX-License-Identifier: MIT
#pragma once

#include "donut/frame/composers.hpp"
#include "donut/math/angles.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/render/raster.hpp"
#include "donut/render/rasterizer.hpp"
#include "donut/scene/model.hpp"
#include "donut/surface/torus.hpp"

namespace donut::bench {

// The straightforward renderer the fast path is measured against, written the way donut.c
// works: every frame, every sample of the theta x phi grid recomputes sin and cos of its theta
// and phi, builds its point and normal, turns both through the three rotations written out term
// by term, projects, and is depth-tested (nearest wins, then lit). Nothing is kept between
// frames and, as in donut.c, back faces are not skipped (BackFaces::Skip adds the per-sample
// facing test, a stronger baseline). Same grid (theta_i = 2 pi i / T, phi_j = 2 pi j / P), same
// ScreenMapping, same kind of Raster and the same compose_text as the fast path, so only the
// method differs.
enum class BackFaces { Draw, Skip };

class BaselineRenderer {
 public:
  explicit BaselineRenderer(BackFaces back_faces = BackFaces::Draw,
                            Vec3d toward_light = kLightFromViewer)
      : back_faces_(back_faces), toward_light_(toward_light) {}

  const Raster& rasterize(const Model& model);
  const CellFrame& render(const Model& model, const LuminanceRamp& ramp);

 private:
  BackFaces back_faces_;
  Vec3d toward_light_;
  Raster raster_;
  CellFrame frame_;
};

// The raster step on its own: the torus of radius `major_radius` sampled `counts` times, turned by
// T(angles) = Z(gamma) Y(beta) X(alpha).
void baseline_rasterize(double major_radius, SampleCounts counts, const EulerAngles& angles,
                        const Scene& scene, BackFaces back_faces, Raster& raster);

}  // namespace donut::bench
