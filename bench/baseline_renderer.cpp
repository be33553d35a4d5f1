// SPDX-License-Identifier: MIT
#include "baseline_renderer.hpp"

#include <cmath>
#include <cstddef>

namespace donut::bench {

void baseline_rasterize(double major_radius, SampleCounts counts, const EulerAngles& angles,
                        const Scene& scene, BackFaces back_faces, Raster& raster) {
  raster.clear();
  if (scene.mapping.empty()) {
    return;
  }
  // Per frame, as donut.c does: the sines and cosines of the three angles.
  const double sin_a = std::sin(angles.alpha), cos_a = std::cos(angles.alpha);
  const double sin_b = std::sin(angles.beta), cos_b = std::cos(angles.beta);
  const double sin_g = std::sin(angles.gamma), cos_g = std::cos(angles.gamma);
  const double width = raster.width();
  const double height = raster.height();
  const Vec3d light = scene.toward_light;
  const bool perspective = scene.mapping.projection == Projection::Perspective;
  const bool skip_back_faces = back_faces == BackFaces::Skip;

  // Turns v by X(alpha), then Y(beta), then Z(gamma), one rotation at a time.
  const auto turn = [&](double x, double y, double z) {
    const double y1 = cos_a * y - sin_a * z;
    const double z1 = sin_a * y + cos_a * z;
    const double x2 = cos_b * x + sin_b * z1;
    const double z2 = -sin_b * x + cos_b * z1;
    return Vec3d{cos_g * x2 - sin_g * y1, sin_g * x2 + cos_g * y1, z2};
  };

  for (int i = 0; i < counts.theta; ++i) {
    for (int j = 0; j < counts.phi; ++j) {
      // Per sample: the four trigonometric calls and the whole rotation, every frame.
      const double theta = kTwoPi * i / counts.theta;
      const double phi = kTwoPi * j / counts.phi;
      const double cos_theta = std::cos(theta), sin_theta = std::sin(theta);
      const double cos_phi = std::cos(phi), sin_phi = std::sin(phi);
      const double ring = major_radius + sin_phi;
      const Vec3d point = turn(ring * cos_theta, ring * sin_theta, cos_phi);
      const Vec3d normal = turn(sin_phi * cos_theta, sin_phi * sin_theta, cos_phi);
      if (skip_back_faces) {
        const Vec3d view = perspective ? point + Vec3d{0.0, 0.0, scene.mapping.camera_distance}
                                       : Vec3d{0.0, 0.0, 1.0};
        if (dot(normal, view) > 0.0) {
          continue;
        }
      }

      const ProjectedPoint projected = scene.mapping.project(point);
      // Written so that NaN lands nowhere too.
      if (!(projected.x >= 0.0 && projected.y >= 0.0 && projected.x < width &&
            projected.y < height)) {
        continue;
      }
      const std::size_t pixel =
          raster.index(static_cast<int>(projected.x), static_cast<int>(projected.y));
      raster.plot(pixel, static_cast<float>(projected.depth),
                  static_cast<float>(dot(normal, light)));
    }
  }
}

const Raster& BaselineRenderer::rasterize(const Model& model) {
  if (raster_.geometry() != model.viewport()) {
    raster_.resize(model.viewport());
  }
  baseline_rasterize(model.cloud().major_radius(), model.cloud().counts(), model.angles(),
                     {model.mapping(), toward_light_}, back_faces_, raster_);
  return raster_;
}

const CellFrame& BaselineRenderer::render(const Model& model, const LuminanceRamp& ramp) {
  compose_text(rasterize(model), {&ramp}, frame_);
  return frame_;
}

}  // namespace donut::bench
