// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "donut/math/angles.hpp"
#include "donut/math/rotation.hpp"
#include "donut/math/vec3.hpp"
#include "donut/render/facing_arcs.hpp"
#include "donut/render/raster.hpp"
#include "donut/render/shadow_map.hpp"
#include "donut/scene/scene.hpp"
#include "donut/surface/torus.hpp"

namespace donut {

// Pass 1, the projection, is built for AVX2 and for any processor on x86 (for any processor
// alone elsewhere). Automatic takes AVX2 where the processor has it; both give the same bits.
enum class ProjectionPass { Automatic, Portable, Avx2 };
bool projection_pass_available(ProjectionPass pass);  // Avx2: on x86 with AVX2 only

// Draws the pristine cloud turned by T(angles) into a raster: in each pixel the nearest sample
// wins, then it is lit (surface_brightness() in lighting.hpp, in float), and with the scene's
// shadows on, shadowed (ShadowMap, from the same samples). Samples facing away from
// the viewer are skipped: on a closed surface a nearer front-facing sample always hides them.
//
// T is applied once per ring (see PristineCloud). Per ring, the front-facing samples form one
// arc of the tube circle, found in closed form, so the per-sample loop goes over that arc only;
// it is split into a branch-free pass that projects a strip of samples, which the compiler
// vectorises, and a pass that depth-tests them into the raster.
// The scratch space is kept between frames, so drawing does not allocate once warmed up.
class Rasterizer {
 public:
  void draw(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
            Raster& raster);
  // The transform and projection without the depth test, for the per-stage benchmarks.
  void transform_only(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
                      Raster& raster);
  // Forces one build of pass 1, for the test that compares them; one that is not available here
  // leaves the choice automatic.
  void use_projection_pass(ProjectionPass pass);

 private:
  // The samples a pass visits: those with n . toward + along_point (n . p) <= 0, n the
  // sample's normal and p its point.
  struct Facing {
    Vec3d toward;
    double along_point;
  };
  template <bool kDepthTest, bool kShaded, bool kFill>
  void draw_strips(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
                   Raster& raster);
  void turn_radials(const PristineCloud& cloud, const Mat3& turn);
  bool use_avx2() const;  // for pass 1 and the shadow pass
  // Calls draw_arc(strip, length) on the arc of each ring or circle that `facing` keeps (defined
  // in torus_arcs.hpp, for both passes).
  template <typename DrawArc>
  void visit_arcs(const PristineCloud& cloud, const Mat3& turn, const Facing& facing,
                  DrawArc&& draw_arc);
  // The shadow map of the cloud turned by `turn`, under the scene's light.
  void cast_shadows(const PristineCloud& cloud, const Mat3& turn, const Scene& scene);

  std::vector<float> radial_x_;  // every ring's radial direction, turned, wrapped
  std::vector<float> radial_y_;
  std::vector<float> radial_z_;
  std::vector<float> depth_;
  std::vector<float> illumination_;
  std::vector<float> fill_;        // the ambient part of illumination_, with shadows
  std::vector<float> pixel_fill_;  // per raster pixel: the ambient part of its light
  std::vector<std::int32_t> pixel_;
  std::vector<std::pair<int, int>> arcs_;  // per ring or circle: its arc's first sample, length
  ShadowMap shadow_map_;
  std::optional<PristineCloud> shadow_cloud_;  // the samples the shadow map is drawn from
  ProjectionPass pass_ = ProjectionPass::Automatic;
};

// One-off convenience: a Rasterizer used once.
void rasterize(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
               Raster& raster);

// The same picture by the seed's method, point by point: each sample's point and normal point go
// through T and the illumination is their difference. Slower; kept to check Rasterizer.
void rasterize_per_sample(const PristineCloud& cloud, const EulerAngles& angles, const Scene& scene,
                          Raster& raster);

}  // namespace donut
