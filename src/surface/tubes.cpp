// SPDX-License-Identifier: MIT
#include "donut/surface/tubes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "donut/math/angles.hpp"

namespace donut {
namespace {

constexpr double kPi = kTwoPi / 2;
// Steps of the numerical integrals behind the extents and the arc length steps; their integrands
// are smooth and most are periodic, so midpoint sums converge fast.
constexpr int kIntegralSteps = 1024;
// The tubes' extents are measured on rings this many and on this many lines along them.
constexpr int kMeasureRings = 1024;
constexpr std::size_t kMeasureLines = 32;
// Runge-Kutta steps per sample where samples are spaced by arc length (the knot's rings, the
// Klein bottle's columns).
constexpr int kArcSubsteps = 4;

SurfaceGrid empty_grid(int u_count, int v_count, int u_min, int v_min) {
  if (u_count < u_min || v_count < v_min) {
    throw std::invalid_argument("a surface grid needs more samples each way");
  }
  SurfaceGrid grid;
  grid.u_count = u_count;
  grid.v_count = v_count;
  const auto total = static_cast<std::size_t>(u_count) * static_cast<std::size_t>(v_count);
  grid.points.resize(total);
  grid.normals.resize(total);
  return grid;
}

void set_sample(SurfaceGrid& grid, int i, int j, Vec3d point, Vec3d normal) {
  const auto index = static_cast<std::size_t>(i) * static_cast<std::size_t>(grid.v_count) +
                     static_cast<std::size_t>(j);
  grid.points[index] = point;
  grid.normals[index] = normal;
}

// --- even steps by arc length along a line u in [0, 2 pi) of a given speed |dP/du| ---

template <typename Speed>
double line_length(const Speed& speed) {
  double sum = 0.0;
  for (int k = 0; k < kIntegralSteps; ++k) sum += speed(kTwoPi * (k + 0.5) / kIntegralSteps);
  return sum * kTwoPi / kIntegralSteps;
}

// u one arc length `step` further on: Runge-Kutta on du/ds = 1 / speed(u).
template <typename Speed>
double arc_step(const Speed& speed, double u, double step) {
  const double h = step / kArcSubsteps;
  for (int k = 0; k < kArcSubsteps; ++k) {
    const double k1 = 1 / speed(u);
    const double k2 = 1 / speed(u + h / 2 * k1);
    const double k3 = 1 / speed(u + h / 2 * k2);
    const double k4 = 1 / speed(u + h * k3);
    u += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return u;
}

// --- the tubes ---

// A frame carried along a curve: the unit tangent and a unit normal across it. With the
// binormal normal x tangent, a ring offset cos(phi) normal + sin(phi) binormal turns so that
// (d/du) x (d/dphi) points out of the tube.
struct Frame {
  Vec3d tangent;
  Vec3d normal;
};

Vec3d binormal(const Frame& frame) {
  return cross(frame.normal, frame.tangent);
}

// Any unit vector across `tangent`: the axis it leans on least, made perpendicular.
Frame first_frame(Vec3d tangent) {
  const Vec3d axis = std::abs(tangent.x) < 0.5 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  return {tangent, normalized(axis - dot(axis, tangent) * tangent)};
}

// Parallel transport: the smallest rotation taking the old tangent a onto the new one b, which
// turns a vector v across a into v - (v.b) (a + b) / (1 + a.b).
Frame transported(const Frame& frame, Vec3d tangent) {
  const double along = dot(frame.normal, tangent) / (1 + dot(frame.tangent, tangent));
  const Vec3d normal = frame.normal - along * (frame.tangent + tangent);
  return {tangent, normalized(normal - dot(normal, tangent) * tangent)};
}

// The frame turned by `angle` about its tangent.
Frame turned(const Frame& frame, double angle) {
  const Vec3d side = cross(frame.tangent, frame.normal);
  return {frame.tangent, std::cos(angle) * frame.normal + std::sin(angle) * side};
}

// One ring of a tube of `radius` around `centre`. across = 1, along = 0 on the tube; a
// hemispherical end has across = sin(beta) and along = -cos(beta) (start) or +cos(beta) (end)
// at angle beta from its pole. The unit normal is the offset direction.
struct Ring {
  Vec3d centre;
  Frame frame;
  double radius;
  double across = 1.0;
  double along = 0.0;
};

Vec3d ring_direction(const Ring& ring, double phi) {
  const Vec3d round = std::cos(phi) * ring.frame.normal + std::sin(phi) * binormal(ring.frame);
  return ring.across * round + ring.along * ring.frame.tangent;
}

void fill_ring(SurfaceGrid& grid, int i, const Ring& ring) {
  for (int j = 0; j < grid.v_count; ++j) {
    const Vec3d normal = ring_direction(ring, kTwoPi * j / grid.v_count);
    set_sample(grid, i, j, ring.centre + ring.radius * normal, normal);
  }
}

// The longest of kMeasureLines lines of constant phi over a walk of rings.
class LineMeter {
 public:
  void add(const Ring& ring) {
    for (std::size_t k = 0; k < kMeasureLines; ++k) {
      const double phi = kTwoPi * static_cast<double>(k) / kMeasureLines;
      const Vec3d point = ring.centre + ring.radius * ring_direction(ring, phi);
      if (started_) {
        lengths_[k] += length(point - last_[k]);
      } else {
        first_[k] = point;
      }
      last_[k] = point;
    }
    started_ = true;
  }
  double longest(bool closed) const {
    double longest = 0.0;
    for (std::size_t k = 0; k < kMeasureLines; ++k) {
      longest = std::max(longest, lengths_[k] + (closed ? length(first_[k] - last_[k]) : 0.0));
    }
    return longest;
  }

 private:
  bool started_ = false;
  std::array<Vec3d, kMeasureLines> first_{};
  std::array<Vec3d, kMeasureLines> last_{};
  std::array<double, kMeasureLines> lengths_{};
};

// --- the torus knot ---

Vec3d knot_velocity(const KnotParams& params, double t) {
  const double pt = params.p * t, qt = params.q * t;
  const double ring = kKnotCoreRadius + kKnotWindRadius * std::cos(qt);
  const double rise = -kKnotWindRadius * params.q * std::sin(qt);
  return {rise * std::cos(pt) - params.p * ring * std::sin(pt),
          rise * std::sin(pt) + params.p * ring * std::cos(pt),
          kKnotWindRadius * params.q * std::cos(qt)};
}

// Calls visit(i, ring) for the knot's u_count rings, evenly spaced by arc length, in order.
// The first pass carries the frame once around to find how far it fails to close; the second
// turns ring i back by that angle times i / u_count, so the last ring meets the first.
template <typename Visit>
void walk_rings(const KnotParams& params, int u_count, Visit&& visit) {
  const auto speed = [&params](double t) { return length(knot_velocity(params, t)); };
  const double step = line_length(speed) / u_count;
  const Frame start = first_frame(normalized(knot_velocity(params, 0.0)));
  Frame frame = start;
  double t = 0.0;
  for (int i = 1; i <= u_count; ++i) {
    t = i == u_count ? 0.0 : arc_step(speed, t, step);
    frame = transported(frame, normalized(knot_velocity(params, t)));
  }
  const double gap = std::atan2(dot(cross(start.normal, frame.normal), start.tangent),
                                dot(start.normal, frame.normal));
  frame = start;
  t = 0.0;
  for (int i = 0; i < u_count; ++i) {
    if (i > 0) {
      t = arc_step(speed, t, step);
      frame = transported(frame, normalized(knot_velocity(params, t)));
    }
    visit(i,
          Ring{knot_curve_point(params, t), turned(frame, -gap * i / u_count), params.tube_radius});
  }
}

// --- the spring ---

struct Helix {
  double end;    // t runs over [0, end]
  double rise;   // height per radian
  double speed;  // arc length per radian
};

Helix helix_of(const SpringParams& params) {
  const double rise = params.pitch / kTwoPi;
  return {kTwoPi * params.turns, rise, std::hypot(params.coil_radius, rise)};
}

Vec3d helix_point(const SpringParams& params, const Helix& helix, double t) {
  return {params.coil_radius * std::cos(t), params.coil_radius * std::sin(t),
          helix.rise * (t - helix.end / 2)};
}

Vec3d helix_tangent(const SpringParams& params, const Helix& helix, double t) {
  return (1 / helix.speed) *
         Vec3d{-params.coil_radius * std::sin(t), params.coil_radius * std::cos(t), helix.rise};
}

// Calls visit(i, ring) for the spring's u_count rings in order: a quarter circle of meridian
// (the hemisphere) at each end and the helix between, all at one spacing along the axis line.
template <typename Visit>
void walk_rings(const SpringParams& params, int u_count, Visit&& visit) {
  const Helix helix = helix_of(params);
  const double cap = kPi / 2 * params.tube_radius;
  const double body = helix.speed * helix.end;
  const double total = 2 * cap + body;
  Frame frame = first_frame(helix_tangent(params, helix, 0.0));
  for (int i = 0; i < u_count; ++i) {
    const double s = total * (i + 0.5) / u_count;
    const double t = std::clamp((s - cap) / helix.speed, 0.0, helix.end);
    frame = transported(frame, helix_tangent(params, helix, t));
    Ring ring{helix_point(params, helix, t), frame, params.tube_radius};
    if (s < cap || s > cap + body) {
      const double beta = (s < cap ? s : total - s) / params.tube_radius;
      ring.across = std::sin(beta);
      ring.along = s < cap ? -std::cos(beta) : std::cos(beta);
    }
    visit(i, ring);
  }
}

// The grid of a tube (a knot's or a spring's): ring i is row i, v_count samples around it.
template <typename Params>
SurfaceGrid tube_grid(const Params& params, int u_count, int v_count, int u_min) {
  SurfaceGrid grid = empty_grid(u_count, v_count, u_min, 3);
  walk_rings(params, u_count, [&grid](int i, const Ring& ring) { fill_ring(grid, i, ring); });
  return grid;
}

// The longest line of constant phi along a tube, measured on kMeasureRings rings; `closed`: the
// last ring joins the first.
template <typename Params>
double longest_tube_line(const Params& params, bool closed) {
  LineMeter meter;
  walk_rings(params, kMeasureRings, [&meter](int, const Ring& ring) { meter.add(ring); });
  return meter.longest(closed);
}

// --- the Moebius strip and the Klein bottle: radial e_r = (cos u, sin u, 0), e_u = e_z x e_r ---
// Their rows are evenly spaced in u, so a line of constant v steps further where it swings out:
// a Moebius strip's edge up to 1.5 times its length over u_count (1.65 on the widest strip), a
// line of the Klein bottle up to 1.3 times. Stepping each line by its own length would slant
// the rows across the surface and lengthen them more than it saves. The Klein bottle's columns
// are spaced evenly along the figure eight.

Vec3d cylindrical(double u, double radial, double around, double up) {
  const double c = std::cos(u), s = std::sin(u);
  return {radial * c - around * s, radial * s + around * c, up};
}

// The Moebius strip's line at s across it.
struct MobiusLine {
  double s;

  Vec3d point(double u) const {
    return cylindrical(u, kMobiusRadius + s * std::cos(u / 2), 0.0, s * std::sin(u / 2));
  }
  // (d/du) x (d/ds) with d/du = (-s h / 2, ring, s c / 2) and d/ds = (c, 0, h) in (e_r, e_u, e_z).
  Vec3d normal(double u) const {
    const double c = std::cos(u / 2), h = std::sin(u / 2);
    const double ring = kMobiusRadius + s * c;
    return normalized(cylindrical(u, ring * h, s / 2, -ring * c));
  }
  double operator()(double u) const {  // the speed |d/du|
    const double ring = kMobiusRadius + s * std::cos(u / 2);
    return std::sqrt(ring * ring + s * s / 4);
  }
};

// The figure eight turned by u / 2: its point (a, b) and its derivative in v.
struct KleinProfile {
  double a, b, da, db;
};

KleinProfile klein_profile(double u, double v) {
  const double c = std::cos(u / 2), h = std::sin(u / 2);
  const double s1 = std::sin(v), s2 = std::sin(2 * v), c1 = std::cos(v), c2 = 2 * std::cos(2 * v);
  return {c * s1 - h * s2, h * s1 + c * s2, c * c1 - h * c2, h * c1 + c * c2};
}

// The speed along the figure eight, the same at every u.
double eight_speed(double v) {
  return std::hypot(std::cos(v), 2 * std::cos(2 * v));
}

// The Klein bottle's line at v.
struct KleinLine {
  double radius;
  double v;

  Vec3d point(double u) const {
    const KleinProfile f = klein_profile(u, v);
    return cylindrical(u, radius + f.a, 0.0, f.b);
  }
  // (d/du) x (d/dv) with d/du = (-b / 2, ring, a / 2) and d/dv = (da, 0, db) in (e_r, e_u, e_z).
  Vec3d normal(double u) const {
    const KleinProfile f = klein_profile(u, v);
    const double ring = radius + f.a;
    return normalized(cylindrical(u, ring * f.db, (f.a * f.da + f.b * f.db) / 2, -ring * f.da));
  }
  double operator()(double u) const {
    const KleinProfile f = klein_profile(u, v);
    const double ring = radius + f.a;
    return std::sqrt(ring * ring + (f.a * f.a + f.b * f.b) / 4);
  }
};

// Column j of `grid`: the line at rows evenly spaced in u over [0, 2 pi).
template <typename Line>
void fill_column(SurfaceGrid& grid, int j, const Line& line) {
  for (int i = 0; i < grid.u_count; ++i) {
    const double u = kTwoPi * i / grid.u_count;
    set_sample(grid, i, j, line.point(u), line.normal(u));
  }
}

double mobius_s(const MobiusParams& params, int j, int v_count) {
  return params.width * (static_cast<double>(j) / (v_count - 1) - 0.5);
}

// The v of the Klein bottle's columns, evenly spaced along the figure eight.
class EightSteps {
 public:
  explicit EightSteps(int count) : step_(line_length(eight_speed) / count) {}
  double v() const { return v_; }
  void advance() { v_ = arc_step(eight_speed, v_, step_); }

 private:
  double step_;
  double v_ = 0.0;
};

}  // namespace

Vec3d knot_curve_point(const KnotParams& params, double t) {
  const double ring = kKnotCoreRadius + kKnotWindRadius * std::cos(params.q * t);
  return {ring * std::cos(params.p * t), ring * std::sin(params.p * t),
          kKnotWindRadius * std::sin(params.q * t)};
}

SurfaceGrid knot_grid(const KnotParams& params, int u_count, int v_count) {
  return tube_grid(params, u_count, v_count, 3);
}

SurfaceExtent knot_extent(const KnotParams& params) {
  return {kKnotCoreRadius + kKnotWindRadius + params.tube_radius, longest_tube_line(params, true),
          kTwoPi * params.tube_radius};
}

SurfaceGrid spring_grid(const SpringParams& params, int u_count, int v_count) {
  return tube_grid(params, u_count, v_count, 2);
}

SurfaceExtent spring_extent(const SpringParams& params) {
  const double half_height = params.pitch * params.turns / 2;
  return {std::hypot(params.coil_radius, half_height) + params.tube_radius,
          longest_tube_line(params, false), kTwoPi * params.tube_radius};
}

Vec3d mobius_point(const MobiusParams& /*params: the width bounds s*/, double u, double s) {
  return MobiusLine{s}.point(u);
}

SurfaceGrid mobius_grid(const MobiusParams& params, int u_count, int v_count) {
  SurfaceGrid grid = empty_grid(u_count, v_count, 3, 2);
  for (int j = 0; j < v_count; ++j) fill_column(grid, j, MobiusLine{mobius_s(params, j, v_count)});
  return grid;
}

SurfaceExtent mobius_extent(const MobiusParams& params) {
  // The edges are the longest lines (the speed squared, (M + s cos(u/2))^2 + s^2 / 4, is convex
  // in s), both as long; every line of constant u is a straight segment across.
  const double edge = params.width / 2;
  return {kMobiusRadius + edge, line_length(MobiusLine{edge}), params.width};
}

Vec3d klein_point(const KleinParams& params, double u, double v) {
  return KleinLine{params.radius, v}.point(u);
}

SurfaceGrid klein_grid(const KleinParams& params, int u_count, int v_count) {
  SurfaceGrid grid = empty_grid(u_count, v_count, 3, 3);
  EightSteps eight(v_count);
  for (int j = 0; j < v_count; ++j, eight.advance()) {
    fill_column(grid, j, KleinLine{params.radius, eight.v()});
  }
  return grid;
}

SurfaceExtent klein_extent(const KleinParams& params) {
  double longest = 0.0;
  EightSteps eight(static_cast<int>(kMeasureLines));
  for (std::size_t k = 0; k < kMeasureLines; ++k, eight.advance()) {
    longest = std::max(longest, line_length(KleinLine{params.radius, eight.v()}));
  }
  // The figure eight's reach is 5/4 (|(sin v, sin 2v)|^2 = 5 s^2 - 4 s^4 with s = sin v, at most
  // 25/16), so no point is further than radius + 5/4 from the origin. Every line of constant u
  // is the whole figure eight.
  return {params.radius + 1.25, longest, line_length(eight_speed)};
}

}  // namespace donut
