// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "donut/math/angles.hpp"
#include "donut/surface/tubes.hpp"

namespace donut {
namespace {

Vec3d at(const SurfaceGrid& grid, const std::vector<Vec3d>& values, int i, int j) {
  const int u = (i + grid.u_count) % grid.u_count;
  const int v = (j + grid.v_count) % grid.v_count;
  return values[static_cast<std::size_t>(u * grid.v_count + v)];
}
Vec3d point(const SurfaceGrid& grid, int i, int j) {
  return at(grid, grid.points, i, j);
}
Vec3d normal(const SurfaceGrid& grid, int i, int j) {
  return at(grid, grid.normals, i, j);
}

// How a grid runs past its last row or column: not at all, back to the first, or back to the
// first reversed (the Moebius strip and the Klein bottle in u).
enum class Wrap { Open, Plain, Flipped };

// Every normal is unit, across both central-difference tangents and on the side of their cross
// product. Rows and columns next to an open or flipped edge are left out.
void expect_normals_fit(const SurfaceGrid& grid, Wrap u_wrap, Wrap v_wrap, double tolerance) {
  const int i_skip = u_wrap == Wrap::Plain ? 0 : 1;
  const int j_skip = v_wrap == Wrap::Plain ? 0 : 1;
  double worst_across = 0.0, worst_side = 1.0;
  for (int i = i_skip; i < grid.u_count - i_skip; ++i) {
    for (int j = j_skip; j < grid.v_count - j_skip; ++j) {
      const Vec3d n = normal(grid, i, j);
      ASSERT_NEAR(length(n), 1.0, 1e-12) << i << ", " << j;
      const Vec3d du = point(grid, i + 1, j) - point(grid, i - 1, j);
      const Vec3d dv = point(grid, i, j + 1) - point(grid, i, j - 1);
      worst_across = std::max(
          {worst_across, std::abs(dot(n, normalized(du))), std::abs(dot(n, normalized(dv)))});
      worst_side = std::min(worst_side, dot(n, normalized(cross(du, dv))));
    }
  }
  EXPECT_LT(worst_across, tolerance);
  EXPECT_GT(worst_side, 1.0 - tolerance);
}

// The longest polyline of constant j (over i) and of constant i (over j), closed as the grid wraps.
struct MeasuredLines {
  double u_length = 0.0;
  double v_length = 0.0;
};

MeasuredLines measured_lines(const SurfaceGrid& grid, Wrap u_wrap, Wrap v_wrap) {
  MeasuredLines lines;
  for (int j = 0; j < grid.v_count; ++j) {
    double sum = 0.0;
    for (int i = 0; i + 1 < grid.u_count; ++i)
      sum += length(point(grid, i + 1, j) - point(grid, i, j));
    const Vec3d last = point(grid, grid.u_count - 1, j);
    if (u_wrap == Wrap::Plain) sum += length(point(grid, 0, j) - last);
    if (u_wrap == Wrap::Flipped) sum += length(point(grid, 0, grid.v_count - 1 - j) - last);
    lines.u_length = std::max(lines.u_length, sum);
  }
  for (int i = 0; i < grid.u_count; ++i) {
    double sum = 0.0;
    for (int j = 0; j + 1 < grid.v_count; ++j)
      sum += length(point(grid, i, j + 1) - point(grid, i, j));
    if (v_wrap == Wrap::Plain) sum += length(point(grid, i, 0) - point(grid, i, grid.v_count - 1));
    lines.v_length = std::max(lines.v_length, sum);
  }
  return lines;
}

// The longest step along any line of constant j and of constant i.
MeasuredLines longest_steps(const SurfaceGrid& grid, Wrap u_wrap, Wrap v_wrap) {
  MeasuredLines steps;
  for (int i = 0; i < grid.u_count; ++i) {
    for (int j = 0; j < grid.v_count; ++j) {
      if (i + 1 < grid.u_count || u_wrap == Wrap::Plain) {
        steps.u_length =
            std::max(steps.u_length, length(point(grid, i + 1, j) - point(grid, i, j)));
      }
      if (j + 1 < grid.v_count || v_wrap == Wrap::Plain) {
        steps.v_length =
            std::max(steps.v_length, length(point(grid, i, j + 1) - point(grid, i, j)));
      }
    }
  }
  return steps;
}

void expect_extent_fits(const SurfaceGrid& grid, const SurfaceExtent& extent, Wrap u_wrap,
                        Wrap v_wrap, double step_margin) {
  const MeasuredLines lines = measured_lines(grid, u_wrap, v_wrap);
  // Counts from these lengths leave no holes: no step is much longer than a length / count.
  const MeasuredLines steps = longest_steps(grid, u_wrap, v_wrap);
  EXPECT_LT(steps.u_length * grid.u_count / extent.u_length, step_margin);
  EXPECT_LT(steps.v_length * grid.v_count / extent.v_length, step_margin);
  EXPECT_NEAR(extent.u_length / lines.u_length, 1.0, 0.03);
  EXPECT_NEAR(extent.v_length / lines.v_length, 1.0, 0.03);
  double furthest = 0.0;
  for (const Vec3d& p : grid.points) furthest = std::max(furthest, length(p));
  EXPECT_LE(furthest, extent.bounding_radius * (1 + 1e-12));
  EXPECT_GT(furthest, 0.98 * extent.bounding_radius);  // and not far off
}

// The centre of ring i: its samples are evenly spaced around a circle.
Vec3d ring_centre(const SurfaceGrid& grid, int i) {
  Vec3d sum{};
  for (int j = 0; j < grid.v_count; ++j) sum = sum + point(grid, i, j);
  return (1.0 / grid.v_count) * sum;
}

// The distance from p to the nearest point of the curve over [0, 2 pi): a dense search, then a
// golden-section search around the best sample.
double distance_to_curve(const std::function<Vec3d(double)>& curve, Vec3d p) {
  constexpr int kSamples = 2048;
  const double step = kTwoPi / kSamples;
  double best_t = 0.0, best = length(curve(0.0) - p);
  for (int k = 1; k < kSamples; ++k) {
    const double d = length(curve(k * step) - p);
    if (d < best) best = d, best_t = k * step;
  }
  const double golden = (std::sqrt(5.0) - 1) / 2;
  double low = best_t - step, high = best_t + step;
  for (int k = 0; k < 80; ++k) {
    const double a = high - golden * (high - low), b = low + golden * (high - low);
    if (length(curve(a) - p) < length(curve(b) - p)) {
      high = b;
    } else {
      low = a;
    }
  }
  return std::min(best, length(curve((low + high) / 2) - p));
}

TEST(Knot, NormalsAreUnitAcrossTheTangentsAndOutward) {
  for (const KnotParams params : {KnotParams{}, KnotParams{3, 2, 0.3}, KnotParams{2, 5, 0.2}}) {
    const SurfaceGrid grid = knot_grid(params, 600, 48);
    ASSERT_EQ(grid.points.size(), 600u * 48u);
    expect_normals_fit(grid, Wrap::Plain, Wrap::Plain, 0.01);
  }
}

TEST(Knot, NoTubeFoldsAtAnyTurnsWithinTheBounds) {
  // The tightest bend of the curves (radius 0.8, at p = 1 and q = 7) is wider than the widest
  // tube, so the rings never overlap their neighbours and the tube keeps its outward side.
  for (int p = kKnotTurnsMin; p <= kKnotTurnsMax; ++p) {
    for (int q = kKnotTurnsMin; q <= kKnotTurnsMax; ++q) {
      if (std::gcd(p, q) != 1) continue;
      SCOPED_TRACE(testing::Message() << "p " << p << ", q " << q);
      expect_normals_fit(knot_grid({p, q, kKnotTubeRadiusMax}, 1200, 24), Wrap::Plain, Wrap::Plain,
                         0.05);
    }
  }
}

TEST(Knot, RingsAreCirclesOfTheTubeRadiusAroundTheCurve) {
  for (const KnotParams params : {KnotParams{}, KnotParams{3, 2, 0.3}}) {
    const SurfaceGrid grid = knot_grid(params, 96, 12);
    const auto curve = [&params](double t) { return knot_curve_point(params, t); };
    for (int i = 0; i < grid.u_count; ++i) {
      const Vec3d centre = ring_centre(grid, i);
      EXPECT_LT(distance_to_curve(curve, centre), 1e-9) << "ring " << i;
      for (int j = 0; j < grid.v_count; ++j) {
        const Vec3d offset = point(grid, i, j) - centre;
        // Nearest to its own ring's centre, at the tube radius: no pinch, no overlap.
        EXPECT_NEAR(distance_to_curve(curve, point(grid, i, j)), params.tube_radius, 1e-9);
        const Vec3d outward = (1 / params.tube_radius) * offset;
        EXPECT_NEAR(length(normal(grid, i, j) - outward), 0.0, 1e-9);
      }
    }
  }
}

// The axis of ring i: across its plane, along the curve.
Vec3d ring_axis(const SurfaceGrid& grid, int i) {
  const Vec3d centre = ring_centre(grid, i);
  const Vec3d axis =
      normalized(cross(point(grid, i, 0) - centre, point(grid, i, grid.v_count / 4) - centre));
  return dot(axis, ring_centre(grid, i + 1) - ring_centre(grid, i - 1)) < 0 ? -1.0 * axis : axis;
}

// The twist of ring i + 1 against ring i: the angle about ring i + 1's axis from ring i's sample
// 0, turned by the least rotation between their axes (Rodrigues), to ring i + 1's sample 0.
double twist(const SurfaceGrid& grid, int i) {
  const Vec3d a = ring_axis(grid, i), b = ring_axis(grid, i + 1);
  const Vec3d from = point(grid, i, 0) - ring_centre(grid, i);
  const Vec3d to = point(grid, i + 1, 0) - ring_centre(grid, i + 1);
  const Vec3d k = normalized(cross(a, b));
  const double angle = std::atan2(length(cross(a, b)), dot(a, b));
  const Vec3d moved = std::cos(angle) * from + std::sin(angle) * cross(k, from) +
                      ((1 - std::cos(angle)) * dot(k, from)) * k;
  return std::atan2(dot(cross(moved, to), b), dot(moved, to));
}

TEST(Knot, FrameTwistsLittleAndEvenlyFromRingToRing) {
  for (const KnotParams params : {KnotParams{}, KnotParams{3, 2, 0.3}, KnotParams{2, 5, 0.2}}) {
    const SurfaceGrid grid = knot_grid(params, 512, 8);
    double low = 10.0, high = -10.0;
    for (int i = 0; i < grid.u_count; ++i) {  // the seam, ring u - 1 to ring 0, too
      low = std::min(low, twist(grid, i));
      high = std::max(high, twist(grid, i));
    }
    // At most half a turn spread over all rings, and the same between any two.
    EXPECT_LT(std::max(-low, high), kTwoPi / 2 / grid.u_count + 1e-4);
    EXPECT_LT(high - low, 1e-9);
  }
}

TEST(Knot, CurveClosesAndTheGridWrapsWithoutASeamRow) {
  for (const KnotParams params : {KnotParams{}, KnotParams{3, 2, 0.3}, KnotParams{7, 4, 0.1}}) {
    const Vec3d start = knot_curve_point(params, 0.0), end = knot_curve_point(params, kTwoPi);
    EXPECT_LT(length(end - start), 1e-12);
    const SurfaceGrid grid = knot_grid(params, 200, 16);
    // Rings evenly spaced along the curve, the step from the last to the first among them.
    double low = 1e9, high = 0.0;
    for (int i = 0; i < grid.u_count; ++i) {
      const double step = length(ring_centre(grid, i + 1) - ring_centre(grid, i));
      low = std::min(low, step);
      high = std::max(high, step);
    }
    EXPECT_LT(high / low, 1.01);
  }
}

TEST(Knot, ExtentBoundsThePointsAndMatchesTheLines) {
  for (const KnotParams params : {KnotParams{}, KnotParams{3, 2, 0.6}, KnotParams{2, 5, 0.3}}) {
    const SurfaceExtent extent = knot_extent(params);
    // Rings stay circles across the curve, so on a tight bend the outer side steps further
    // than the longest line's average.
    expect_extent_fits(knot_grid(params, 800, 64), extent, Wrap::Plain, Wrap::Plain, 1.35);
  }
  EXPECT_NEAR(knot_extent(KnotParams{}).bounding_radius, 3.0, 0.1);
}

TEST(Spring, NormalsAreUnitAndAcrossTheTangentsOnTheTubeAndTheCaps) {
  for (const SpringParams params :
       {SpringParams{}, SpringParams{0.5, 1.0, 0.8, 0.5}, SpringParams{8.0, 4.0, 3.0, 0.1}}) {
    // Square cells, as counts from the extent make them: the caps get as many rows as their
    // meridians are long. Where a cap meets the tube the meridian's curvature jumps (1 / r to
    // about 0), so there a central difference is off by about a quarter of a cell's angle.
    const SurfaceExtent extent = spring_extent(params);
    const auto u_count = static_cast<int>(48 * extent.u_length / extent.v_length);
    expect_normals_fit(spring_grid(params, u_count, 48), Wrap::Open, Wrap::Plain, 0.04);
  }
}

TEST(Spring, EndsAreCappedByHemispheres) {
  const SpringParams params;
  const SurfaceGrid grid = spring_grid(params, 400, 32);
  const double rise = params.pitch / kTwoPi, end = kTwoPi * params.turns;
  const Vec3d first_centre{params.coil_radius, 0.0, -rise * end / 2};
  const Vec3d last_centre{params.coil_radius * std::cos(end), params.coil_radius * std::sin(end),
                          rise * end / 2};
  for (int i : {0, 1, 2, grid.u_count - 3, grid.u_count - 2, grid.u_count - 1}) {
    const Vec3d centre = i < 3 ? first_centre : last_centre;
    for (int j = 0; j < grid.v_count; ++j) {
      EXPECT_NEAR(length(point(grid, i, j) - centre), params.tube_radius, 1e-12);
    }
  }
  // The first and last rings are small circles next to the poles, smaller than a ring step.
  const double step =
      length(ring_centre(grid, grid.u_count / 2 + 1) - ring_centre(grid, grid.u_count / 2));
  EXPECT_LT(length(point(grid, 0, 0) - ring_centre(grid, 0)), step);
  EXPECT_LT(length(point(grid, grid.u_count - 1, 0) - ring_centre(grid, grid.u_count - 1)), step);
}

TEST(Spring, ExtentBoundsThePointsAndMatchesTheLines) {
  for (const SpringParams params :
       {SpringParams{}, SpringParams{0.5, 1.0, 0.8, 0.5}, SpringParams{8.0, 4.0, 3.0, 0.1}}) {
    expect_extent_fits(spring_grid(params, 1600, 64), spring_extent(params), Wrap::Open,
                       Wrap::Plain, 1.35);
  }
  EXPECT_NEAR(spring_extent(SpringParams{}).bounding_radius, 3.0, 0.1);
}

TEST(Mobius, NormalsAreUnitAndAcrossTheTangents) {
  for (double width : {kMobiusWidthMin, 2.0, kMobiusWidthMax}) {
    expect_normals_fit(mobius_grid({width}, 400, 21), Wrap::Flipped, Wrap::Open, 0.01);
  }
}

TEST(Mobius, NormalFlipsAfterOneLoop) {
  const SurfaceGrid grid = mobius_grid({}, 120, 11);
  const int middle = grid.v_count / 2;
  for (int i = 0; i + 1 < grid.u_count; ++i) {
    EXPECT_GT(dot(normal(grid, i, middle), normal(grid, i + 1, middle)), 0.9);
  }
  // One more step along the centre line lands on the first sample, facing the other way.
  EXPECT_LT(length(point(grid, 0, middle) - point(grid, grid.u_count - 1, middle)),
            1.01 * length(point(grid, 1, middle) - point(grid, 0, middle)));
  EXPECT_LT(dot(normal(grid, grid.u_count - 1, middle), normal(grid, 0, middle)), -0.9);
}

TEST(Mobius, ExtentBoundsThePointsAndMatchesTheLines) {
  for (double width : {kMobiusWidthMin, 2.0, kMobiusWidthMax}) {
    // Rows evenly in u: the edge runs faster where it swings out, more so on a wide strip.
    expect_extent_fits(mobius_grid({width}, 800, 32), mobius_extent({width}), Wrap::Flipped,
                       Wrap::Open, 1.7);
  }
  EXPECT_NEAR(mobius_extent({}).bounding_radius, 3.0, 0.1);
}

TEST(Klein, NormalsAreUnitAndAcrossTheTangents) {
  for (double radius : {kKleinRadiusMin, 1.75, kKleinRadiusMax}) {
    // The figure eight bends tightly at the ends of its loops: a central difference across a
    // bend is off by 0.02 here, a quarter of that at twice the counts.
    expect_normals_fit(klein_grid({radius}, 800, 200), Wrap::Flipped, Wrap::Plain, 0.025);
  }
}

TEST(Klein, PointsAreFiniteAndTheGridClosesUpBothWays) {
  const KleinParams params;
  const SurfaceGrid grid = klein_grid(params, 90, 40);
  for (std::size_t k = 0; k < grid.points.size(); ++k) {
    ASSERT_TRUE(std::isfinite(grid.points[k].x) && std::isfinite(grid.points[k].y) &&
                std::isfinite(grid.points[k].z));
    ASSERT_TRUE(std::isfinite(grid.normals[k].x));
  }
  // Once round in u the surface is back at the start with v reversed, (2 pi, v) = (0, -v), and
  // the grid's last row steps onto its first read backwards as far as from row to row.
  for (double v : {0.0, 0.4, 1.9, 3.3, 5.0}) {
    EXPECT_LT(length(klein_point(params, kTwoPi, v) - klein_point(params, 0.0, -v)), 1e-12);
  }
  const int last = grid.u_count - 1;
  for (int j = 0; j < grid.v_count; ++j) {
    const double step = length(point(grid, last, j) - point(grid, last - 1, j));
    EXPECT_NEAR(length(point(grid, 0, grid.v_count - j) - point(grid, last, j)), step, 0.05 * step);
  }
  // Round in v: the last column steps onto the first as far as from column to column.
  for (int i = 0; i < grid.u_count; ++i) {
    const double step = length(point(grid, i, 1) - point(grid, i, 0));
    EXPECT_NEAR(length(point(grid, i, 0) - point(grid, i, grid.v_count - 1)), step, 0.02 * step);
  }
}

TEST(Klein, ExtentBoundsThePointsAndMatchesTheLines) {
  for (double radius : {kKleinRadiusMin, 1.75, kKleinRadiusMax}) {
    // Rows evenly in u: a line of constant v runs faster where it swings out.
    expect_extent_fits(klein_grid({radius}, 800, 200), klein_extent({radius}), Wrap::Flipped,
                       Wrap::Plain, 1.35);
  }
  EXPECT_NEAR(klein_extent({}).bounding_radius, 3.0, 0.1);
}

TEST(Tubes, FactsOfEachSurface) {
  static_assert(kKnotClosed && kKnotOrientable);
  static_assert(kSpringClosed && kSpringOrientable);
  static_assert(!kMobiusClosed && !kMobiusOrientable);
  static_assert(kKleinClosed && !kKleinOrientable);
  EXPECT_THROW(knot_grid({}, 2, 8), std::invalid_argument);
  EXPECT_THROW(mobius_grid({}, 8, 1), std::invalid_argument);
}

}  // namespace
}  // namespace donut
