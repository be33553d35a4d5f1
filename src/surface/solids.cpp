// SPDX-License-Identifier: MIT
#include "donut/surface/solids.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "donut/math/angles.hpp"

namespace donut {
namespace {

constexpr double kQuarterTurn = kTwoPi / 4.0;
constexpr int kFaces = 6;

// |x|^power with the sign of x.
double signed_power(double x, double power) {
  return std::copysign(std::pow(std::abs(x), power), x);
}

// The grid of a surface that is the cube grid's directions carried out by `point_of`.
template <typename PointOf, typename NormalOf>
void build_cube_grid(int n, SurfaceGrid& grid, PointOf point_of, NormalOf normal_of) {
  if (n < 1) {
    throw std::invalid_argument("a cube grid needs at least one sample each way");
  }
  grid.u_count = kFaces * n;
  grid.v_count = n;
  const auto total = static_cast<std::size_t>(grid.u_count) * static_cast<std::size_t>(n);
  grid.points.resize(total);
  grid.normals.resize(total);
  std::size_t at = 0;
  for (int face = 0; face < kFaces; ++face) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j, ++at) {
        grid.points[at] = point_of(cube_grid_direction(face, i, j, n));
        grid.normals[at] = normal_of(grid.points[at]);
      }
    }
  }
}

// The largest distance between neighbours of the surface's cube grid at n = kProbe, over the
// angle between them: the fastest the surface moves per radian of grid angle, either way.
template <typename PointOf>
SurfaceExtent probed_extent(PointOf point_of) {
  constexpr int kProbe = 48;
  constexpr double kSlack = 1.05;  // the probe sees neighbours kProbe apart, not infinitely near
  const double step = kQuarterTurn / kProbe;
  double fastest = 0.0;
  double radius = 0.0;
  for (int face = 0; face < kFaces; ++face) {
    for (int i = 0; i < kProbe; ++i) {
      for (int j = 0; j < kProbe; ++j) {
        const Vec3d here = point_of(cube_grid_direction(face, i, j, kProbe));
        radius = std::max(radius, length(here));
        if (i + 1 < kProbe) {
          fastest = std::max(
              fastest, length(point_of(cube_grid_direction(face, i + 1, j, kProbe)) - here) / step);
        }
        if (j + 1 < kProbe) {
          fastest = std::max(
              fastest, length(point_of(cube_grid_direction(face, i, j + 1, kProbe)) - here) / step);
        }
      }
    }
  }
  const double line = kSlack * fastest * kQuarterTurn;
  return {radius, kFaces * line, line};
}

}  // namespace

Vec3d cube_grid_direction(int face, int i, int j, int n) {
  // Equal angles across the face, at the cells' centres.
  const double a = std::tan(kQuarterTurn * ((i + 0.5) / n - 0.5));
  const double b = std::tan(kQuarterTurn * ((j + 0.5) / n - 0.5));
  Vec3d d;
  switch (face) {
    case 0: d = {1.0, a, b}; break;
    case 1: d = {-1.0, -a, b}; break;
    case 2: d = {-a, 1.0, b}; break;
    case 3: d = {a, -1.0, b}; break;
    case 4: d = {a, b, 1.0}; break;
    default: d = {-a, b, -1.0}; break;
  }
  return normalized(d);
}

SurfaceExtent sphere_extent() {
  // Along a grid line through a face's centre the direction turns at one radian per radian; off
  // it, slower.
  return {1.0, kFaces * kQuarterTurn, kQuarterTurn};
}

void build_sphere(int n, SurfaceGrid& grid) {
  build_cube_grid(
      n, grid, [](Vec3d d) { return d; }, [](Vec3d p) { return p; });
}

double superquadric_gauge(const SuperquadricExponents& e, Vec3d p) {
  const double across =
      std::pow(std::abs(p.x), 2.0 / e.east_west) + std::pow(std::abs(p.y), 2.0 / e.east_west);
  const double f =
      std::pow(across, e.east_west / e.north_south) + std::pow(std::abs(p.z), 2.0 / e.north_south);
  // f grows as t^(2 / north_south) along a ray: its root of that degree is the gauge.
  return std::pow(f, e.north_south / 2.0);
}

Vec3d superquadric_point(const SuperquadricExponents& e, Vec3d direction) {
  return (1.0 / superquadric_gauge(e, direction)) * direction;
}

Vec3d superquadric_normal(const SuperquadricExponents& e, Vec3d p) {
  // The gradient of f, without the common factor 2 / north_south.
  const double across =
      std::pow(std::abs(p.x), 2.0 / e.east_west) + std::pow(std::abs(p.y), 2.0 / e.east_west);
  const double outer = across > 0.0 ? std::pow(across, e.east_west / e.north_south - 1.0) : 0.0;
  const double inner = 2.0 / e.east_west - 1.0;
  const Vec3d gradient{outer * signed_power(p.x, inner), outer * signed_power(p.y, inner),
                       signed_power(p.z, 2.0 / e.north_south - 1.0)};
  // Where the gradient vanishes (an octahedron's tip), the radial direction will do.
  return dot(gradient, gradient) > 1e-300 ? normalized(gradient) : normalized(p);
}

SurfaceExtent superquadric_extent(const SuperquadricExponents& e) {
  SurfaceExtent extent = probed_extent([&e](Vec3d d) { return superquadric_point(e, d); });
  // The probe's cells miss the axes, the edges' middles and the corners, where the farthest
  // points are (a rounded cube's corners, an octahedron's tips).
  for (const Vec3d d :
       {Vec3d{1, 0, 0}, Vec3d{0, 0, 1}, Vec3d{1, 1, 0}, Vec3d{1, 0, 1}, Vec3d{1, 1, 1}}) {
    extent.bounding_radius = std::max(extent.bounding_radius, length(superquadric_point(e, d)));
  }
  return extent;
}

void build_superquadric(const SuperquadricExponents& e, int n, SurfaceGrid& grid) {
  build_cube_grid(
      n, grid, [&e](Vec3d d) { return superquadric_point(e, d); },
      [&e](Vec3d p) { return superquadric_normal(e, p); });
}

}  // namespace donut
