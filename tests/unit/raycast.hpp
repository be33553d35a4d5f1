// SPDX-License-Identifier: MIT
#pragma once

// An independent picture of the torus and of meshes for the renderer's tests: exact rays, no
// sampling.

#include <cmath>
#include <optional>
#include <utility>

#include "donut/math/rotation.hpp"
#include "donut/mesh/mesh.hpp"
#include "donut/scene/projection.hpp"
#include "donut/surface/solids.hpp"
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

inline double view_depth(const Vec3d& hit, const ScreenMapping& mapping) {
  return mapping.projection == Projection::Perspective ? hit.z + mapping.camera_distance : hit.z;
}

// Where the ray meets the sphere of `radius` about the origin first: its entry and exit, or none.
inline std::optional<std::pair<double, double>> sphere_span(const Ray& ray, double radius) {
  const double b = dot(ray.origin, ray.direction);
  const double c = dot(ray.origin, ray.origin) - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) {
    return std::nullopt;
  }
  return std::pair{-b - std::sqrt(disc), -b + std::sqrt(disc)};
}

// The unit sphere, exactly (it looks the same at any orientation).
inline std::optional<RayHit> cast_sphere(const Ray& ray, const ScreenMapping& mapping) {
  const auto span = sphere_span(ray, 1.0);
  if (!span) {
    return std::nullopt;
  }
  const Vec3d hit = ray.origin + span->first * ray.direction;
  return RayHit{view_depth(hit, mapping), normalized(hit)};
}

// A superquadric, in its own frame: its gauge minus 1 is convex along the ray, so its lowest
// point (golden section) says whether the ray meets it, and bisection before it finds where.
inline std::optional<RayHit> cast_superquadric(const Ray& ray, const Mat3& turn,
                                               const SuperquadricExponents& exponents,
                                               double bounding_radius,
                                               const ScreenMapping& mapping) {
  const Mat3 back = transposed(turn);
  const Ray local{back * ray.origin, back * ray.direction};
  const auto span = sphere_span(local, bounding_radius * 1.001);
  if (!span) {
    return std::nullopt;
  }
  const auto gauge = [&](double t) {
    return superquadric_gauge(exponents, local.origin + t * local.direction) - 1.0;
  };
  double low = span->first, high = span->second;
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = high - golden * (high - low), b = low + golden * (high - low);
  double at_a = gauge(a), at_b = gauge(b);
  for (int step = 0; step < 44; ++step) {
    if (at_a < at_b) {
      high = b, b = a, at_b = at_a;
      a = high - golden * (high - low), at_a = gauge(a);
    } else {
      low = a, a = b, at_a = at_b;
      b = low + golden * (high - low), at_b = gauge(b);
    }
  }
  double inside = 0.5 * (low + high);
  if (gauge(inside) > 0.0) {
    return std::nullopt;
  }
  double outside = span->first;
  for (int step = 0; step < 36; ++step) {
    const double mid = 0.5 * (inside + outside);
    (gauge(mid) > 0.0 ? outside : inside) = mid;
  }
  const Vec3d local_hit = local.origin + inside * local.direction;
  const Vec3d hit = ray.origin + inside * ray.direction;
  return RayHit{view_depth(hit, mapping), turn * superquadric_normal(exponents, local_hit)};
}

}  // namespace donut::testing

// The same for a triangle mesh (its unit sphere scaled by `scale`, then turned by `turn`): the
// nearest triangle the ray meets (Moeller and Trumbore), its face normal turned towards the ray.
namespace donut::testing {

// Where the ray meets triangle (a, a + ab, a + ac) before `before` (Moeller and Trumbore): the
// distance along it and the weights of b and c there. `flat`: determinants below it are edge-on.
struct TriangleMeeting {
  double distance, weight_b, weight_c;
};

inline std::optional<TriangleMeeting> meet_triangle(const Ray& ray, Vec3d a, Vec3d ab, Vec3d ac,
                                                    double before, double flat) {
  const Vec3d p = cross(ray.direction, ac);
  const double determinant = dot(ab, p);
  if (std::abs(determinant) < flat) {
    return std::nullopt;
  }
  const Vec3d from_a = ray.origin - a;
  const double u = dot(from_a, p) / determinant;
  const Vec3d q = cross(from_a, ab);
  const double v = dot(ray.direction, q) / determinant;
  const double distance = dot(ac, q) / determinant;
  if (u < 0.0 || v < 0.0 || u + v > 1.0 || distance <= 0.0 || distance >= before) {
    return std::nullopt;
  }
  return TriangleMeeting{distance, u, v};
}

inline std::optional<RayHit> cast(const Ray& ray, const Mat3& turn, double scale, const Mesh& mesh,
                                  const ScreenMapping& mapping) {
  const auto place = [&](std::uint32_t corner) {
    const Vec3f v = mesh.vertices[corner];
    return turn * (scale * Vec3d{static_cast<double>(v.x), static_cast<double>(v.y),
                                 static_cast<double>(v.z)});
  };
  std::optional<RayHit> nearest;
  double nearest_t = 1e300;
  for (const TriangleIndices& t : mesh.triangles) {
    const Vec3d a = place(t[0]);
    const Vec3d ab = place(t[1]) - a;
    const Vec3d ac = place(t[2]) - a;
    const auto met = meet_triangle(ray, a, ab, ac, nearest_t, 1e-14);
    if (!met) {
      continue;
    }
    const double distance = met->distance;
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
