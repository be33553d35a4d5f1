// SPDX-License-Identifier: MIT
#pragma once

// An independent picture of the torus for the renderer's tests: exact rays, no sampling.

#include <cmath>
#include <optional>

#include "donut/math/rotation.hpp"
#include "donut/scene/projection.hpp"
#include "donut/surface/torus.hpp"
#include "mat3_checks.hpp"

namespace donut::testing {

struct RayHit {
  double depth;  // along the view axis, as the raster measures it
  Vec3d normal;  // unit, in view coordinates
};

inline double torus_distance(Vec3d p, double major_radius) {
  const double ring = std::hypot(p.x, p.y) - major_radius;
  return std::hypot(ring, p.z) - kTubeRadius;
}

// Sphere tracing in the torus's own frame (T^-1 = T^T); the distance function is exact.
inline std::optional<RayHit> cast(const Ray& ray, const Mat3& turn, double major_radius,
                                  const ScreenMapping& mapping) {
  const Mat3 back = transposed(turn);
  const Vec3d origin = back * ray.origin;
  const Vec3d direction = back * ray.direction;
  double t = 0.0;
  for (int step = 0; step < 20000 && t < 1e4; ++step) {
    const Vec3d p = origin + t * direction;
    const double d = torus_distance(p, major_radius);
    if (d < 1e-9) {
      const double radial = std::hypot(p.x, p.y);
      const Vec3d core{major_radius * p.x / radial, major_radius * p.y / radial, 0.0};
      const Vec3d normal = turn * normalized(p - core);
      const Vec3d hit = ray.origin + t * ray.direction;
      const double depth =
          mapping.projection == Projection::Perspective ? hit.z + mapping.camera_distance : hit.z;
      return RayHit{depth, normal};
    }
    t += d;
  }
  return std::nullopt;
}

}  // namespace donut::testing
