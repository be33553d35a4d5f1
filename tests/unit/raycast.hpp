// SPDX-License-Identifier: MIT
#pragma once

// An independent picture of the torus and of meshes for the renderer's tests: exact rays, no
// sampling.

#include <cmath>
#include <optional>

#include "donut/math/rotation.hpp"
#include "donut/mesh/mesh.hpp"
#include "donut/scene/projection.hpp"
#include "donut/surface/torus.hpp"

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
  const Mat3 back = turn.transposed();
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

// The same for a triangle mesh (its unit sphere scaled by `scale`, then turned by `turn`): the
// nearest triangle the ray meets (Moeller and Trumbore), its face normal turned towards the ray.
namespace donut::testing {

inline std::optional<RayHit> cast(const Ray& ray, const Mat3& turn, double scale, const Mesh& mesh,
                                  const ScreenMapping& mapping) {
  const auto place = [&](std::uint32_t corner) {
    const Vec3f v = mesh.vertices[corner];
    return turn * (scale * Vec3d{v.x, v.y, v.z});
  };
  std::optional<RayHit> nearest;
  double nearest_t = 1e300;
  for (const TriangleIndices& t : mesh.triangles) {
    const Vec3d a = place(t[0]);
    const Vec3d ab = place(t[1]) - a;
    const Vec3d ac = place(t[2]) - a;
    const Vec3d p = cross(ray.direction, ac);
    const double determinant = dot(ab, p);
    if (std::abs(determinant) < 1e-14) {
      continue;
    }
    const Vec3d from_a = ray.origin - a;
    const double u = dot(from_a, p) / determinant;
    const Vec3d q = cross(from_a, ab);
    const double v = dot(ray.direction, q) / determinant;
    const double distance = dot(ac, q) / determinant;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || distance <= 0.0 || distance >= nearest_t) {
      continue;
    }
    nearest_t = distance;
    Vec3d normal = normalized(cross(ab, ac));
    if (dot(normal, ray.direction) > 0.0) {
      normal = -1.0 * normal;
    }
    const Vec3d hit = ray.origin + distance * ray.direction;
    const double depth =
        mapping.projection == Projection::Perspective ? hit.z + mapping.camera_distance : hit.z;
    nearest = RayHit{depth, normal};
  }
  return nearest;
}

}  // namespace donut::testing
