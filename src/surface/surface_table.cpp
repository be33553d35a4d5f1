// SPDX-License-Identifier: MIT
#include "donut/surface/surface_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "donut/math/angles.hpp"
#include "donut/surface/solids.hpp"

namespace donut {
namespace {

// The torus: values R and r, the tube's radius.
SurfaceExtent torus_extent(const SurfaceValues& v) {
  return {v[0] + v[1], kTwoPi * (v[0] + v[1]), kTwoPi * v[1]};
}

void build_torus(const SurfaceValues& v, int u, int w, SurfaceGrid& grid) {
  grid.u_count = std::max(1, u);
  grid.v_count = std::max(1, w);
  const auto total =
      static_cast<std::size_t>(grid.u_count) * static_cast<std::size_t>(grid.v_count);
  grid.points.resize(total);
  grid.normals.resize(total);
  std::size_t at = 0;
  for (int i = 0; i < grid.u_count; ++i) {
    for (int j = 0; j < grid.v_count; ++j, ++at) {
      const double theta = kTwoPi * i / grid.u_count;
      const double phi = kTwoPi * j / grid.v_count;
      grid.normals[at] = torus_unit_normal(theta, phi);
      const Vec3d radial{std::cos(theta), std::sin(theta), 0.0};
      grid.points[at] = v[0] * radial + v[1] * grid.normals[at];
    }
  }
}

// A cube grid of n x n a face holds u = 6 n across and v = n down: the smallest n with both.
int cube_grid_side(int u, int v) {
  return std::max({1, (u + 5) / 6, v});
}

SurfaceExtent sphere_row_extent(const SurfaceValues&) {
  return sphere_extent();
}

void build_sphere_row(const SurfaceValues&, int u, int v, SurfaceGrid& grid) {
  build_sphere(cube_grid_side(u, v), grid);
}

SurfaceExtent superquadric_row_extent(const SurfaceValues& v) {
  return superquadric_extent({v[0], v[1]});
}

void build_superquadric_row(const SurfaceValues& v, int u, int w, SurfaceGrid& grid) {
  build_superquadric({v[0], v[1]}, cube_grid_side(u, w), grid);
}

constexpr SurfaceParameter kNoParameter{};

const std::array kSurfaces = {
    SurfaceSpec{
        .name = "torus",
        .description = "the donut: a tube of radius r around a circle of radius R",
        .kind = SurfaceKind::Torus,
        .parameter_count = 2,
        .parameters = {{{"R", "R", "the major radius, centre to tube", 1.0, 10.0, 2.0, 0.25},
                        {"r", "r", "the tube's radius", 0.25, 1.0, 1.0, 0.05},
                        kNoParameter}},
        .closed = true,
        .orientable = true,
        .extent = torus_extent,
        .build = build_torus},
    SurfaceSpec{.name = "sphere",
                .description = "the unit sphere, sampled evenly (a cube sphere: no poles)",
                .kind = SurfaceKind::Grid,
                .parameter_count = 0,
                .parameters = {{kNoParameter, kNoParameter, kNoParameter}},
                .closed = true,
                .orientable = true,
                .extent = sphere_row_extent,
                .build = build_sphere_row},
    SurfaceSpec{.name = "superquadric",
                .description = "Barr's superellipsoid: small exponents a rounded cube, 1 and 1 "
                               "a sphere, 2 and 2 an octahedron",
                .kind = SurfaceKind::Grid,
                .parameter_count = 2,
                .parameters = {{{"e1", "e1", "the north-south exponent", 0.2, 2.0, 0.3, 0.1},
                                {"e2", "e2", "the east-west exponent", 0.2, 2.0, 0.3, 0.1},
                                kNoParameter}},
                .closed = true,
                .orientable = true,
                .extent = superquadric_row_extent,
                .build = build_superquadric_row},
};

}  // namespace

SurfaceValues SurfaceSpec::default_values() const {
  SurfaceValues values{};
  for (std::size_t k = 0; k < parameter_count; ++k) {
    values[k] = parameters[k].default_value;
  }
  return values;
}

SurfaceValues SurfaceSpec::clamped(const SurfaceValues& values) const {
  SurfaceValues within = values;
  for (std::size_t k = 0; k < parameter_count; ++k) {
    within[k] = std::clamp(values[k], parameters[k].low, parameters[k].high);
  }
  return within;
}

static_assert(kSurfaces.size() <= kMaxSurfaces);

std::span<const SurfaceSpec> surface_table() {
  return kSurfaces;
}

SurfaceValueTable default_surface_values() {
  SurfaceValueTable values{};
  for (std::size_t i = 0; i < kSurfaces.size(); ++i) {
    values[i] = kSurfaces[i].default_values();
  }
  return values;
}

std::optional<std::size_t> find_surface(std::string_view name) {
  for (std::size_t i = 0; i < kSurfaces.size(); ++i) {
    if (kSurfaces[i].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::string surface_names() {
  std::string names;
  for (const SurfaceSpec& spec : kSurfaces) {
    names += names.empty() ? "" : ", ";
    names += spec.name;
  }
  return names;
}

double torus_cloud_radius(const SurfaceValues& values) {
  return values[0] / values[1];
}

}  // namespace donut
