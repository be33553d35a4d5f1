// SPDX-License-Identifier: MIT
#pragma once

// What the renderer's property tests share: a picture drawn at a geometry, the orientations to
// try, the covered box, and the comparison with ray casting.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "donut/math/rotation.hpp"
#include "donut/render/rasterizer.hpp"
#include "donut/scene/projection.hpp"
#include "donut/scene/sampling.hpp"
#include "raycast.hpp"

namespace donut::testing {

constexpr double kPi = kTwoPi / 2.0;

struct Picture {
  ScreenMapping mapping;
  PristineCloud cloud;
  Raster raster;
};

// `max_samples`: the limit of the automatic density (the mode's, for sub-cell rasters).
inline Picture draw(double major_radius, Projection projection, RasterGeometry geometry,
                    const EulerAngles& angles, Vec3d light = kLightFromViewer,
                    std::int64_t max_samples = kMaxSamples) {
  const ScreenMapping mapping = fit_to_raster(major_radius, projection, geometry);
  const SampleCounts counts =
      scaled_counts(automatic_sample_counts(major_radius, mapping), 1.0, max_samples);
  Picture picture{mapping, PristineCloud(major_radius, counts), Raster(geometry)};
  rasterize(picture.cloud, angles, {mapping, light}, picture.raster);
  return picture;
}

inline std::string describe(double major_radius, Projection projection, RasterGeometry g,
                            const EulerAngles& a) {
  return "R=" + std::to_string(major_radius) +
         (projection == Projection::Perspective ? " perspective " : " orthographic ") +
         std::to_string(g.width) + "x" + std::to_string(g.height) + " angles " +
         std::to_string(a.alpha) + "," + std::to_string(a.beta) + "," + std::to_string(a.gamma);
}

// Face-on, edge-on both ways, two oblique, then random ones; the first `count` of those.
inline std::vector<EulerAngles> test_orientations(int count) {
  std::vector<EulerAngles> angles = {
      {0, 0, 0}, {kPi / 2, 0, 0}, {0, kPi / 2, 0}, {kPi / 4, kPi / 4, 0}, {1.0, 0.5, 0.25}};
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  while (static_cast<int>(angles.size()) < count) {
    angles.push_back({angle(random), angle(random), angle(random)});
  }
  angles.resize(static_cast<std::size_t>(count));
  return angles;
}

struct Bounds {
  int top, bottom, left, right;
};

// The smallest box holding every covered pixel.
inline Bounds covered_bounds(const Raster& raster) {
  Bounds box{raster.height(), -1, raster.width(), -1};
  for (int y = 0; y < raster.height(); ++y) {
    for (int x = 0; x < raster.width(); ++x) {
      if (raster.covered(x, y)) {
        box = {std::min(box.top, y), std::max(box.bottom, y), std::min(box.left, x),
               std::max(box.right, x)};
      }
    }
  }
  return box;
}

struct RayCastComparison {
  int must_cover = 0;  // pixels the surface covers whole
  int holes = 0;       // of those, not drawn
  int compared = 0;    // drawn pixels the surface covers whole
  int wrong_depth = 0;
  int wrong_light = 0;
};

// The picture is what the rays see: no holes in what the surface covers whole, and another depth
// or light at few pixels (2, and 1 in 100 more: where a fold grazes the view inside a pixel,
// depth changes steeply between rays).
inline void expect_as_the_rays_see(const RayCastComparison& result, const std::string& where) {
  EXPECT_EQ(result.holes, 0) << where << " of " << result.must_cover;
  const int allowed = 2 + result.compared / 100;
  EXPECT_LE(result.wrong_depth, allowed) << where << " of " << result.compared;
  EXPECT_LE(result.wrong_light, allowed) << where << " of " << result.compared;
}

struct Range {
  double low = 1e300, high = -1e300;
  void add(double value) {
    low = std::min(low, value);
    high = std::max(high, value);
  }
  // Samples sit anywhere in the pixel, rays on a grid: allow for the gaps between rays.
  bool holds(double value) const {
    const double slack = 0.25 * (high - low) + 0.01;
    return value >= low - slack && value <= high + slack;
  }
};

// What the rays through pixel (x, y) see: `across` x `across` of them, at the centres of as many
// sub-pixels or, `to_edges`, on a grid that includes the pixel's edges.
struct PixelSeen {
  int hits = 0;
  Range depth, illumination;
};

template <typename Cast>
PixelSeen seen_in_pixel(const ScreenMapping& mapping, Cast& cast, Vec3d light, int x, int y,
                        int across, bool to_edges) {
  PixelSeen seen;
  const double step = to_edges ? 1.0 / (across - 1) : 1.0 / across;
  const double offset = to_edges ? 0.0 : step / 2;
  for (int i = 0; i < across; ++i) {
    for (int j = 0; j < across; ++j) {
      const auto hit = cast(mapping.ray_through(x + offset + i * step, y + offset + j * step));
      if (hit) {
        ++seen.hits;
        seen.depth.add(hit->depth);
        seen.illumination.add(dot(hit->normal, light));
      }
    }
  }
  return seen;
}

// Casts a 4x4 grid of rays through every pixel. The drawn depth and light must lie within what
// the rays see there: a far surface drawn over a near one, or a wrong light, falls outside. Where
// they do not, 17 x 17 rays out to the pixel's edges look again: a sample of a near surface
// that only crosses the pixel's border lies between the first rays.
// `row_step`: only every so many rows, to keep large rasters quick. `cast(ray)` is the surface's
// exact picture: an optional RayHit.
template <typename Cast>
RayCastComparison compare_raster_with_rays(const Raster& raster, const ScreenMapping& mapping,
                                           Cast cast, Vec3d light, int row_step = 1) {
  constexpr int kRaysAcross = 4;
  constexpr int kRaysToTheEdges = 17;
  RayCastComparison result;
  for (int y = 0; y < raster.height(); y += row_step) {
    for (int x = 0; x < raster.width(); ++x) {
      const PixelSeen seen = seen_in_pixel(mapping, cast, light, x, y, kRaysAcross, false);
      if (seen.hits < kRaysAcross * kRaysAcross) {
        continue;  // an edge: rays miss parts of the pixel where samples may be
      }
      ++result.must_cover;
      result.holes += raster.covered(x, y) ? 0 : 1;
      if (!raster.covered(x, y)) {
        continue;
      }
      ++result.compared;
      const auto depth = static_cast<double>(raster.depth(x, y));
      const auto illumination = static_cast<double>(raster.illumination(x, y));
      if (seen.depth.holds(depth) && seen.illumination.holds(illumination)) {
        continue;
      }
      const PixelSeen closer = seen_in_pixel(mapping, cast, light, x, y, kRaysToTheEdges, true);
      result.wrong_depth += closer.depth.holds(depth) ? 0 : 1;
      result.wrong_light += closer.illumination.holds(illumination) ? 0 : 1;
    }
  }
  return result;
}

// Drawn pixels that no ray through them or their eight neighbours meets (4 x 4 rays a pixel):
// the surface is drawn only where it is, within a pixel at its edges.
template <typename Cast>
int count_strays(const Raster& raster, const ScreenMapping& mapping, Cast cast) {
  constexpr int kRaysAcross = 4;
  int strays = 0;
  for (int y = 0; y < raster.height(); ++y) {
    for (int x = 0; x < raster.width(); ++x) {
      bool met = !raster.covered(x, y);
      for (int i = 0; i < 3 * kRaysAcross && !met; ++i) {
        for (int j = 0; j < 3 * kRaysAcross && !met; ++j) {
          met = cast(mapping.ray_through(x - 1 + (i + 0.5) / kRaysAcross,
                                         y - 1 + (j + 0.5) / kRaysAcross))
                    .has_value();
        }
      }
      strays += met ? 0 : 1;
    }
  }
  return strays;
}

inline RayCastComparison compare_with_rays(const Picture& picture, double major_radius,
                                           const EulerAngles& angles, Vec3d light,
                                           int row_step = 1) {
  const Mat3 turn = rotation_zyx(angles);
  return compare_raster_with_rays(
      picture.raster, picture.mapping,
      [&](const Ray& ray) { return testing::cast(ray, turn, major_radius, picture.mapping); },
      light, row_step);
}

}  // namespace donut::testing
