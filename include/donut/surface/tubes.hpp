// SPDX-License-Identifier: MIT
#pragma once

#include "donut/math/vec3.hpp"
#include "donut/surface/surface_grid.hpp"

namespace donut {

// Four surfaces beyond the torus, each sampled once on a u x v grid (SurfaceGrid): two tubes
// around a curve (the torus knot and the spring), the Moebius strip and the figure-8 Klein
// bottle. Each default is scaled so that its bounding radius is about the default torus's (3).
// Where the surface closes up in a parameter the grid wraps there: sample u_count (or v_count)
// would be sample 0 again, so no seam row is stored twice. The tubes' rings are evenly spaced
// along their curve's arc length and their samples evenly spaced around the tube.

// The (p, q) torus knot: the curve that turns p times around the z axis while it winds q times
// around the core circle of a torus of radii kKnotCoreRadius and kKnotWindRadius, and the tube
// of tube_radius around it. p and q are best coprime (else the curve runs gcd(p, q) times over
// itself); wide tubes on many turns may cross themselves. u runs along the curve, v around the
// tube; both wrap. The rings are carried by parallel transport (a rotation-minimising frame) and
// the angle by which that frame fails to close after one loop is spread evenly over the rings,
// so the tube neither twists nor pinches.
struct KnotParams {
  int p = 2;  // trefoil
  int q = 3;
  double tube_radius = 0.45;
};
inline constexpr int kKnotTurnsMin = 1;
inline constexpr int kKnotTurnsMax = 7;  // for p and for q
inline constexpr double kKnotTubeRadiusMin = 0.1;
// The widest tube stays below the trefoil's strand gap (0.75) and below the radius of every
// curve's tightest bend within the bounds (0.8, at p = 1 and q = 7), so no tube folds.
inline constexpr double kKnotTubeRadiusMax = 0.6;
inline constexpr double kKnotCoreRadius = 1.8;
inline constexpr double kKnotWindRadius = 0.75;
inline constexpr bool kKnotClosed = true;
inline constexpr bool kKnotOrientable = true;

// The curve at t in [0, 2 pi): ((C + W cos qt) cos pt, (C + W cos qt) sin pt, W sin qt).
Vec3d knot_curve_point(const KnotParams& params, double t);
SurfaceGrid knot_grid(const KnotParams& params, int u_count, int v_count);
SurfaceExtent knot_extent(const KnotParams& params);

// A helical tube: `turns` turns of a helix of radius coil_radius about the z axis, rising by
// `pitch` a turn and centred on the origin, with a tube of tube_radius around it, closed by a
// hemisphere at each end (so closed and orientable, no hole to look into). u runs from one end's
// pole to the other's (rows at the centres of u_count equal steps, so no row sits on a pole),
// v around the tube, wrapping. Tubes wider than half the pitch touch the next turn.
struct SpringParams {
  double turns = 3.0;
  double pitch = 1.2;
  double coil_radius = 1.8;
  double tube_radius = 0.5;
};
inline constexpr double kSpringTurnsMin = 0.5;
inline constexpr double kSpringTurnsMax = 8.0;
inline constexpr double kSpringPitchMin = 1.0;
inline constexpr double kSpringPitchMax = 4.0;
inline constexpr double kSpringCoilRadiusMin = 0.8;
inline constexpr double kSpringCoilRadiusMax = 3.0;
inline constexpr double kSpringTubeRadiusMin = 0.1;
inline constexpr double kSpringTubeRadiusMax = 0.5;
inline constexpr bool kSpringClosed = true;
inline constexpr bool kSpringOrientable = true;

SurfaceGrid spring_grid(const SpringParams& params, int u_count, int v_count);
SurfaceExtent spring_extent(const SpringParams& params);

// The Moebius strip of the given width around a centre circle of radius kMobiusRadius:
// ((M + s cos(u/2)) cos u, (M + s cos(u/2)) sin u, s sin(u/2)), s across the strip. u in
// [0, 2 pi) wraps with a flip (row u_count would be row 0 reversed: (2 pi, s) is (0, -s)); v
// runs from edge to edge, both edges sampled. One-sided, with a boundary.
struct MobiusParams {
  double width = 2.0;
};
inline constexpr double kMobiusWidthMin = 0.4;
inline constexpr double kMobiusWidthMax = 3.0;
inline constexpr double kMobiusRadius = 2.0;
inline constexpr bool kMobiusClosed = false;
inline constexpr bool kMobiusOrientable = false;

Vec3d mobius_point(const MobiusParams& params, double u, double s);
SurfaceGrid mobius_grid(const MobiusParams& params, int u_count, int v_count);
SurfaceExtent mobius_extent(const MobiusParams& params);

// The figure-8 Klein bottle: the figure eight (sin v, sin 2v), turned by u/2 as it is carried
// around a circle of the given radius: ((r + a) cos u, (r + a) sin u, b) with
// a = cos(u/2) sin v - sin(u/2) sin 2v and b = sin(u/2) sin v + cos(u/2) sin 2v. The grid's
// columns are evenly spaced along the figure eight, its rows evenly in u. Both wrap; u with a
// flip (row u_count would be row 0 with v reversed: (2 pi, v) is (0, -v)). One-sided, without
// boundary, and it crosses itself along the figure eight's waist.
struct KleinParams {
  double radius = 1.75;
};
inline constexpr double kKleinRadiusMin = 1.3;  // above the figure eight's reach (1.25)
inline constexpr double kKleinRadiusMax = 4.0;
inline constexpr bool kKleinClosed = true;
inline constexpr bool kKleinOrientable = false;

Vec3d klein_point(const KleinParams& params, double u, double v);
SurfaceGrid klein_grid(const KleinParams& params, int u_count, int v_count);
SurfaceExtent klein_extent(const KleinParams& params);

}  // namespace donut
