// SPDX-License-Identifier: MIT
#pragma once

#include "donut/math/vec3.hpp"
#include "donut/surface/surface_grid.hpp"

namespace donut {

// The sphere and the superquadric are sampled on a cube grid: each of the six faces of a cube
// carries an n x n grid at equal angles (the gnomonic "cube sphere"), packed u-major as six faces
// of n columns (u_count = 6 n, v_count = n), and each grid direction is carried out radially onto
// the surface. Unlike latitude and longitude, that has no pole where samples crowd or a seam
// where they thin out: on the unit sphere neighbours are at most pi / (2 n) apart.

// The unit sphere. `n` samples each way on each face.
SurfaceExtent sphere_extent();
void build_sphere(int n, SurfaceGrid& grid);

// Barr's superquadric (superellipsoid) of unit half-axes:
// (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, with n = `north_south` and e = `east_west`.
// Both 1 make the unit sphere; both small a rounded cube; both 2 an octahedron.
struct SuperquadricExponents {
  double north_south = 1.0;
  double east_west = 1.0;
};
// Where the ray from the centre along `direction` (any length) meets the surface, and the unit
// outward normal there.
Vec3d superquadric_point(const SuperquadricExponents& exponents, Vec3d direction);
Vec3d superquadric_normal(const SuperquadricExponents& exponents, Vec3d point);
// The radial gauge: 1 on the surface, below inside, above outside; t times the point gives t
// times the gauge.
double superquadric_gauge(const SuperquadricExponents& exponents, Vec3d point);
SurfaceExtent superquadric_extent(const SuperquadricExponents& exponents);
void build_superquadric(const SuperquadricExponents& exponents, int n, SurfaceGrid& grid);

// The cube grid's direction for face f (0 to 5) at cell (i, j) of n x n, unit length.
Vec3d cube_grid_direction(int face, int i, int j, int n);

}  // namespace donut
