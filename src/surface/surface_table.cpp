// SPDX-License-Identifier: MIT
#include "donut/surface/surface_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "donut/math/angles.hpp"
#include "donut/surface/solids.hpp"
#include "donut/surface/tubes.hpp"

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

// The tubes' and strips' rows (tubes.hpp): their values as those functions take them.
KnotParams knot_of(const SurfaceValues& v) {
  return {static_cast<int>(std::lround(v[0])), static_cast<int>(std::lround(v[1])), v[2]};
}
SpringParams spring_of(const SurfaceValues& v) {
  return {v[0], v[1], SpringParams{}.coil_radius, v[2]};
}
SurfaceExtent knot_row_extent(const SurfaceValues& v) {
  return knot_extent(knot_of(v));
}
void build_knot_row(const SurfaceValues& v, int u, int w, SurfaceGrid& grid) {
  grid = knot_grid(knot_of(v), u, w);
}
SurfaceExtent spring_row_extent(const SurfaceValues& v) {
  return spring_extent(spring_of(v));
}
void build_spring_row(const SurfaceValues& v, int u, int w, SurfaceGrid& grid) {
  grid = spring_grid(spring_of(v), u, w);
}
SurfaceExtent mobius_row_extent(const SurfaceValues& v) {
  return mobius_extent({v[0]});
}
void build_mobius_row(const SurfaceValues& v, int u, int w, SurfaceGrid& grid) {
  grid = mobius_grid({v[0]}, u, w);
}
SurfaceExtent klein_row_extent(const SurfaceValues& v) {
  return klein_extent({v[0]});
}
void build_klein_row(const SurfaceValues& v, int u, int w, SurfaceGrid& grid) {
  grid = klein_grid({v[0]}, u, w);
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
    SurfaceSpec{.name = "knot",
                .description = "a tube around the (p,q) torus knot, the trefoil by default",
                .kind = SurfaceKind::Grid,
                .parameter_count = 3,
                .parameters = {{{"p", "p", "turns about the axis", kKnotTurnsMin, kKnotTurnsMax,
                                 2.0, 1.0, true},
                                {"q", "q", "windings around the core", kKnotTurnsMin, kKnotTurnsMax,
                                 3.0, 1.0, true},
                                {"tube", "tube", "the tube's radius", kKnotTubeRadiusMin,
                                 kKnotTubeRadiusMax, KnotParams{}.tube_radius, 0.05}}},
                .closed = kKnotClosed,
                .orientable = kKnotOrientable,
                .extent = knot_row_extent,
                .build = build_knot_row},
    SurfaceSpec{.name = "spring",
                .description = "a helical tube closed by a cap at each end",
                .kind = SurfaceKind::Grid,
                .parameter_count = 3,
                .parameters = {{{"turns", "turns", "the helix's turns", kSpringTurnsMin,
                                 kSpringTurnsMax, SpringParams{}.turns, 0.5},
                                {"pitch", "pitch", "the rise per turn", kSpringPitchMin,
                                 kSpringPitchMax, SpringParams{}.pitch, 0.2},
                                {"tube", "tube", "the tube's radius", kSpringTubeRadiusMin,
                                 kSpringTubeRadiusMax, SpringParams{}.tube_radius, 0.05}}},
                .closed = kSpringClosed,
                .orientable = kSpringOrientable,
                .extent = spring_row_extent,
                .build = build_spring_row},
    SurfaceSpec{.name = "mobius",
                .description = "the Moebius strip: one side, one edge",
                .kind = SurfaceKind::Grid,
                .parameter_count = 1,
                .parameters = {{{"width", "width", "the strip's width", kMobiusWidthMin,
                                 kMobiusWidthMax, MobiusParams{}.width, 0.2},
                                kNoParameter,
                                kNoParameter}},
                .closed = kMobiusClosed,
                .orientable = kMobiusOrientable,
                .extent = mobius_row_extent,
                .build = build_mobius_row},
    SurfaceSpec{.name = "klein",
                .description = "the figure-8 Klein bottle: one side, crossing itself",
                .kind = SurfaceKind::Grid,
                .parameter_count = 1,
                .parameters = {{{"radius", "radius", "the circle the figure eight goes round",
                                 kKleinRadiusMin, kKleinRadiusMax, KleinParams{}.radius, 0.25},
                                kNoParameter,
                                kNoParameter}},
                .closed = kKleinClosed,
                .orientable = kKleinOrientable,
                .extent = klein_row_extent,
                .build = build_klein_row},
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

static_assert(kSurfaces.size() < kMaxSurfaces);  // and a row for a loaded mesh (scene/model)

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
