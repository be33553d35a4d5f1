// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "donut/frame/composers.hpp"
#include "donut/math/rotation.hpp"
#include "donut/render/grid_rasterizer.hpp"
#include "donut/render/rasterizer.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/sampling.hpp"
#include "donut/surface/solids.hpp"
#include "donut/surface/surface_table.hpp"
#include "raycast.hpp"
#include "render_checks.hpp"

namespace donut {
namespace {

using namespace testing;  // NOLINT: the shared checks

// The covered pixels on the row through the middle, as columns right of the centre.
std::vector<int> covered_columns_right_of_centre(const Raster& raster, int row) {
  std::vector<int> columns;
  for (int x = raster.width() / 2; x < raster.width(); ++x) {
    if (raster.covered(x, row)) {
      columns.push_back(x);
    }
  }
  return columns;
}

TEST(Render, FaceOnRingHasRadiusRatioOfTorusInOrthographic) {
  const RasterGeometry geometry{400, 150, 2.0};
  for (double major_radius : {2.0, 3.0}) {
    const Picture picture = draw(major_radius, Projection::Orthographic, geometry, {});
    const double scale = picture.mapping.scale_x;
    const auto columns = covered_columns_right_of_centre(picture.raster, geometry.height / 2);
    ASSERT_FALSE(columns.empty());
    const double centre = picture.mapping.center_x;
    const double inner = columns.front() - centre;     // first covered pixel's left edge
    const double outer = columns.back() + 1 - centre;  // last covered pixel's right edge
    EXPECT_NEAR(inner, (major_radius - 1) * scale, 1.0) << "R=" << major_radius;
    EXPECT_NEAR(outer, (major_radius + 1) * scale, 1.0) << "R=" << major_radius;
    EXPECT_NEAR(inner / outer, (major_radius - 1) / (major_radius + 1), 0.01);
    // And the hole is empty: no covered pixel between the centre and the inner edge.
    EXPECT_FALSE(picture.raster.covered(geometry.width / 2, geometry.height / 2));
  }
}

TEST(Render, FaceOnIsRoundOnScreen) {
  // Cells twice as tall as wide: the vertical radius in rows is half the horizontal one in columns.
  const RasterGeometry geometry{300, 150, 2.0};
  const Picture picture = draw(2.0, Projection::Orthographic, geometry, {});
  const Bounds box = covered_bounds(picture.raster);
  const double across = box.right - box.left + 1;
  const double down = box.bottom - box.top + 1;
  EXPECT_NEAR(across / down, 2.0, 0.05);
}

TEST(Render, BrightestAtRadiusRUnderTheDefaultLight) {
  const RasterGeometry geometry{400, 150, 2.0};
  for (double major_radius : {2.0, 3.0}) {
    const Picture picture = draw(major_radius, Projection::Orthographic, geometry, {});
    const int row = geometry.height / 2;
    int brightest = -1;
    float best = -2.0F;
    for (int x : covered_columns_right_of_centre(picture.raster, row)) {
      if (picture.raster.illumination(x, row) > best) {
        best = picture.raster.illumination(x, row);
        brightest = x;
      }
    }
    EXPECT_GT(best, 0.99F);
    EXPECT_NEAR(brightest + 0.5 - picture.mapping.center_x, major_radius * picture.mapping.scale_x,
                1.5);
    // Dimmer towards both edges of the tube.
    const auto columns = covered_columns_right_of_centre(picture.raster, row);
    EXPECT_LT(picture.raster.illumination(columns.front(), row), 0.3F);
    EXPECT_LT(picture.raster.illumination(columns.back(), row), 0.3F);
  }
}

TEST(Render, FaceOnPictureIsSymmetric) {
  for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    const RasterGeometry geometry{120, 40, 2.0};
    const Picture picture = draw(2.0, projection, geometry, {});
    int mismatches = 0, covered = 0;
    for (int y = 0; y < geometry.height; ++y) {
      for (int x = 0; x < geometry.width; ++x) {
        const bool here = picture.raster.covered(x, y);
        covered += here ? 1 : 0;
        mismatches += here != picture.raster.covered(geometry.width - 1 - x, y) ? 1 : 0;
        mismatches += here != picture.raster.covered(x, geometry.height - 1 - y) ? 1 : 0;
      }
    }
    EXPECT_GT(covered, 1000);
    EXPECT_LE(mismatches, covered / 200);
  }
}

TEST(Render, KeepsAMarginAtEveryOrientationAndRadius) {
  for (RasterGeometry geometry :
       {RasterGeometry{20, 6, 2.0}, RasterGeometry{80, 24, 2.0}, RasterGeometry{37, 41, 2.0},
        RasterGeometry{200, 60, 2.0}, RasterGeometry{80, 24, 1.0}}) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      for (double major_radius : {kMinMajorRadius, 1.5, 2.0, 4.0, kMaxMajorRadius}) {
        for (const EulerAngles& angles : test_orientations(45)) {
          const Picture picture = draw(major_radius, projection, geometry, angles);
          const Raster& r = picture.raster;
          bool clean = true;
          for (int x = 0; x < r.width(); ++x) {
            clean = clean && !r.covered(x, 0) && !r.covered(x, r.height() - 1);
          }
          for (int y = 0; y < r.height(); ++y) {
            clean = clean && !r.covered(0, y) && !r.covered(r.width() - 1, y);
          }
          ASSERT_TRUE(clean) << describe(major_radius, projection, geometry, angles);
        }
      }
    }
  }
}

TEST(Render, FillsMostOfTheScreenFaceOn) {
  for (RasterGeometry geometry :
       {RasterGeometry{40, 12, 2.0}, RasterGeometry{80, 24, 2.0}, RasterGeometry{100, 30, 2.0},
        RasterGeometry{200, 60, 2.0}, RasterGeometry{400, 150, 2.0}, RasterGeometry{40, 60, 2.0}}) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      const Bounds box = covered_bounds(draw(2.0, projection, geometry, {}).raster);
      const double down = (box.bottom - box.top + 1.0) / geometry.height;
      const double across = (box.right - box.left + 1.0) / geometry.width;
      EXPECT_GE(std::max(down, across), 0.75) << describe(2.0, projection, geometry, {});
    }
  }
}

TEST(Render, NoHolesAndRightDepthAndLightAgainstRayCasting) {
  const std::vector<RasterGeometry> sizes = {{20, 6, 2.0},   {40, 12, 2.0},  {80, 24, 2.0},
                                             {132, 43, 2.0}, {200, 60, 2.0}, {400, 150, 2.0}};
  for (RasterGeometry geometry : sizes) {
    const int orientations = geometry.width >= 400 ? 3 : geometry.width >= 200 ? 5 : 10;
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      for (const EulerAngles& angles : test_orientations(orientations)) {
        const Picture picture = draw(2.0, projection, geometry, angles);
        const auto result = compare_with_rays(picture, 2.0, angles, kLightFromViewer);
        const std::string where = describe(2.0, projection, geometry, angles);
        if (geometry.width >= 40) {
          EXPECT_GT(result.must_cover, 0) << where;
        }
        expect_as_the_rays_see(result, where);
      }
    }
  }
}

TEST(Render, NoHolesAcrossRadiiAndCellAspects) {
  for (double major_radius : {kMinMajorRadius, 1.5, 3.0, 6.0, kMaxMajorRadius}) {
    for (RasterGeometry geometry :
         {RasterGeometry{80, 24, 2.0}, RasterGeometry{80, 40, 1.0}, RasterGeometry{60, 24, 3.0}}) {
      for (const EulerAngles& angles : test_orientations(8)) {
        const Picture picture = draw(major_radius, Projection::Perspective, geometry, angles);
        const auto result = compare_with_rays(picture, major_radius, angles, kLightFromViewer);
        EXPECT_EQ(result.holes, 0)
            << describe(major_radius, Projection::Perspective, geometry, angles);
      }
    }
  }
}

TEST(Render, NearestPointWinsBeforeLighting) {
  // Lit from behind, every visible point faces away from the light: the silhouette is the same
  // as when lit from the front, and every cell shows the dimmest glyph.
  const RasterGeometry geometry{100, 30, 2.0};
  const LuminanceRamp ramp("test", {".", "o", "O", "@"}, "test");
  for (const EulerAngles& angles : test_orientations(11)) {
    const Picture front = draw(2.0, Projection::Orthographic, geometry, angles);
    const Picture back = draw(2.0, Projection::Orthographic, geometry, angles, {0, 0, 1});
    CellFrame text;
    compose_text(back.raster, {&ramp}, text);
    for (int y = 0; y < geometry.height; ++y) {
      for (int x = 0; x < geometry.width; ++x) {
        ASSERT_EQ(front.raster.covered(x, y), back.raster.covered(x, y));
        if (back.raster.covered(x, y)) {
          ASSERT_EQ(front.raster.depth(x, y), back.raster.depth(x, y));
          ASSERT_LE(back.raster.illumination(x, y), 1e-6F);
          ASSERT_EQ(text.at(x, y).glyph, U'.');
        }
      }
    }
  }
}

TEST(Render, EdgeOnTheNearTubeHidesTheFarOne) {
  // Turned a quarter about x, the ring is seen edge-on: near and far tubes share pixels.
  // With light from the right, compare against ray casting, which only sees the near surface.
  const RasterGeometry geometry{120, 40, 2.0};
  const EulerAngles angles{kPi / 2, 0.0, 0.0};
  const Vec3d light = normalized(Vec3d{1.0, 0.0, -0.2});
  const Picture picture = draw(2.0, Projection::Perspective, geometry, angles, light);
  const auto result = compare_with_rays(picture, 2.0, angles, light);
  EXPECT_GT(result.compared, 500);
  EXPECT_EQ(result.holes, 0);
  EXPECT_LE(result.wrong_depth, result.compared / 100);
  EXPECT_LE(result.wrong_light, result.compared / 100);
}

TEST(Render, RingTransformMatchesTheSeedsPerSampleMethod) {
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    for (const EulerAngles& angles : test_orientations(15)) {
      const RasterGeometry geometry{120, 40, 2.0};
      const Picture fast = draw(2.0, projection, geometry, angles);
      Raster seed(geometry);
      rasterize_per_sample(fast.cloud, angles, {fast.mapping, kLightFromViewer}, seed);
      int differing = 0, covered = 0, other_sample = 0;
      for (int y = 0; y < geometry.height; ++y) {
        for (int x = 0; x < geometry.width; ++x) {
          covered += seed.covered(x, y) ? 1 : 0;
          if (seed.covered(x, y) != fast.raster.covered(x, y)) {
            ++differing;
          } else if (seed.covered(x, y) &&
                     (std::abs(seed.depth(x, y) - fast.raster.depth(x, y)) > 1e-4F ||
                      std::abs(seed.illumination(x, y) - fast.raster.illumination(x, y)) > 1e-4F)) {
            ++other_sample;
          }
        }
      }
      // float against double: a sample on a pixel edge may land on the other side.
      EXPECT_LE(differing, 2) << describe(2.0, projection, geometry, angles);
      EXPECT_LE(other_sample, 3) << describe(2.0, projection, geometry, angles);
      EXPECT_GT(covered, 500);
    }
  }
}

// The rasterizer goes ring by ring when the rings are the long way (phi >= theta) and circle by
// circle around the axis otherwise; the automatic density always takes the second, so the first
// is tried here with explicit counts. Both must draw the seed's picture.
TEST(Render, BothOrientationsMatchTheSeedsPerSampleMethod) {
  const RasterGeometry geometry{120, 40, 2.0};
  for (const SampleCounts counts :
       {SampleCounts{90, 314}, SampleCounts{314, 90}, SampleCounts{4, 5}, SampleCounts{5, 4},
        SampleCounts{600, 601}, SampleCounts{601, 600}}) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      const ScreenMapping mapping = fit_to_raster(2.0, projection, geometry);
      const PristineCloud cloud(2.0, counts);
      for (const EulerAngles& angles : test_orientations(6)) {
        Raster fast(geometry), seed(geometry);
        rasterize(cloud, angles, {mapping, kLightFromViewer}, fast);
        rasterize_per_sample(cloud, angles, {mapping, kLightFromViewer}, seed);
        int differing = 0, other_sample = 0;
        for (int y = 0; y < geometry.height; ++y) {
          for (int x = 0; x < geometry.width; ++x) {
            if (seed.covered(x, y) != fast.covered(x, y)) {
              ++differing;
            } else if (seed.covered(x, y) &&
                       (std::abs(seed.depth(x, y) - fast.depth(x, y)) > 1e-4F ||
                        std::abs(seed.illumination(x, y) - fast.illumination(x, y)) > 1e-4F)) {
              ++other_sample;
            }
          }
        }
        std::ostringstream where;  // (GCC 12 warns, wrongly, of overlap in chained string +)
        where << counts.theta << "x" << counts.phi << " "
              << describe(2.0, projection, geometry, angles);
        // float against double: a sample on a pixel edge, or grazing the view edge-on, may
        // land otherwise; a grid of 20 samples has a few of those at a quarter turn.
        EXPECT_LE(differing, counts.total() < 100 ? 4 : 2) << where.str();
        EXPECT_LE(other_sample, 3) << where.str();
      }
    }
  }
}

// Pass 1 is built for AVX2 and for any processor; the first is what x86 machines use, the
// second what every other one does, so the two must draw the same bits: both orientations, both
// projections, the seed's light and a shaded one.
TEST(Render, PortableAndAvx2ProjectionPassesDrawTheSameBits) {
  if (!projection_pass_available(ProjectionPass::Avx2)) {
    GTEST_SKIP() << "no AVX2 pass on this processor";
  }
  const RasterGeometry geometry{160, 50, 2.0};
  const std::size_t pixels = static_cast<std::size_t>(geometry.width * geometry.height);
  Rasterizer portable, avx2;
  portable.use_projection_pass(ProjectionPass::Portable);
  avx2.use_projection_pass(ProjectionPass::Avx2);
  int compared = 0;
  for (const SampleCounts counts :
       {SampleCounts{90, 314}, SampleCounts{314, 90}, SampleCounts{601, 600}, SampleCounts{5, 4}}) {
    const PristineCloud cloud(2.0, counts);
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      const ScreenMapping mapping = fit_to_raster(2.0, projection, geometry);
      for (const Scene& scene : {Scene{mapping, kLightFromViewer},
                                 Scene{mapping, light_presets().back().toward, 0.25, 0.6}}) {
        for (const EulerAngles& angles : test_orientations(8)) {
          Raster by_portable(geometry), by_avx2(geometry);
          portable.draw(cloud, angles, scene, by_portable);
          avx2.draw(cloud, angles, scene, by_avx2);
          const auto same = [&](const float* a, const float* b) {
            return std::equal(a, a + pixels, b, [](float x, float y) {
              return std::bit_cast<std::uint32_t>(x) == std::bit_cast<std::uint32_t>(y);
            });
          };
          EXPECT_TRUE(same(by_portable.depth_data(), by_avx2.depth_data()) &&
                      same(by_portable.illumination_data(), by_avx2.illumination_data()))
              << counts.theta << "x" << counts.phi << " "
              << (scene.plain_light() ? "plain " : "shaded ")
              << describe(2.0, projection, geometry, angles);
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 4 * 2 * 2 * 8);
}

TEST(Render, EmptyAndTinyRastersAreSafe) {
  for (RasterGeometry geometry : {RasterGeometry{0, 0, 2.0}, RasterGeometry{1, 1, 2.0},
                                  RasterGeometry{2, 3, 2.0}, RasterGeometry{3, 1, 2.0}}) {
    const Picture picture = draw(2.0, Projection::Perspective, geometry, {0.3, 0.2, 0.1});
    for (int y = 0; y < geometry.height; ++y) {
      for (int x = 0; x < geometry.width; ++x) {
        EXPECT_FALSE(picture.raster.covered(x, y));
      }
    }
  }
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// The rasterizer's per-sample facing test, in float as it is there: normal n = s radial +
// c axis, point p = R radial + n; front-facing where the result is <= 0.
float float_facing(Projection projection, const Vec3f& radial, const Vec3f& axis, float s, float c,
                   float major_radius, float distance) {
  const Vec3f n = s * radial + c * axis;
  const Vec3f p = major_radius * radial + n;
  return projection == Projection::Perspective ? n.x * p.x + n.y * p.y + n.z * (p.z + distance)
                                               : n.z;
}

bool in_strips(const SampleStrips& strips, int j) {
  for (int k = 0; k < strips.count; ++k) {
    if (j >= strips.begin[k] && j < strips.end[k]) {
      return true;
    }
  }
  return false;
}

int strip_length(const SampleStrips& strips) {
  int length = 0;
  for (int k = 0; k < strips.count; ++k) {
    length += strips.end[k] - strips.begin[k];
  }
  return length;
}

TEST(FrontFacingStrips, AlongACircleAroundTheAxisToo) {
  // Circle by circle (phi fixed, theta varying), the facing test is linear in cos theta and
  // sin theta: the strips the rasterizer asks for must hold every sample its float test keeps.
  std::mt19937 random(78);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    for (double major_radius : {kMinMajorRadius, 2.0, kMaxMajorRadius}) {
      for (int count : {4, 9, 314, 2000}) {
        const PristineCloud cloud(major_radius, {count, 8});
        const double distance =
            projection == Projection::Perspective ? camera_distance(major_radius) : 0.0;
        for (int trial = 0; trial < 200; ++trial) {
          const Mat3 turn = rotation_zyx({angle(random), angle(random), angle(random)});
          const Vec3d tx = turn.column(0), ty = turn.column(1), axis = turn.column(2);
          const double phi = angle(random);
          const double s = std::sin(phi), c = std::cos(phi);
          // As the rasterizer asks: the frame's wave, scaled by sin phi.
          const bool perspective = projection == Projection::Perspective;
          const SampleStrips strips = front_facing_strips(
              scaled_wave(perspective ? facing_wave(distance * ty.z, distance * tx.z)
                                      : facing_wave(ty.z, tx.z),
                          s),
              perspective ? major_radius * s + 1.0 + distance * c * axis.z : c * axis.z, count);
          const auto r = static_cast<float>(major_radius);
          const auto d = static_cast<float>(distance);
          const Vec3f v = to_float(axis);
          const auto sf = static_cast<float>(s), cf = static_cast<float>(c);
          int kept = 0;
          for (int i = 0; i < count; ++i) {
            const PristineCloud::Ring& ring = cloud.rings()[static_cast<std::size_t>(i)];
            const Vec3f u = to_float(ring.cos_theta * tx + ring.sin_theta * ty);
            if (float_facing(projection, u, v, sf, cf, r, d) <= 0.0F) {
              ++kept;
              ASSERT_TRUE(in_strips(strips, i)) << "sample " << i << " of " << count;
            }
          }
          EXPECT_LE(strip_length(strips), std::min(count, kept + 8 + count / 50));
        }
      }
    }
  }
}

TEST(FrontFacingStrips, AScaledWaveIsTheWaveOfTheScaledCoefficients) {
  // a sin x + b cos x = amplitude sin(x + phase), checked at a few x, with amplitude >= 0 (the
  // strips take a negative one for "faces away everywhere"); the phase is fast_atan2's, within
  // 1.2e-5 rad. A wave scaled from another is, but for rounding, the wave of the scaled
  // coefficients (negative factors turn the phase by pi), so the strips are those as well.
  std::mt19937 random(79);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double a = value(random), b = value(random), factor = value(random);
    const FacingWave direct = facing_wave(factor * a, factor * b);
    const FacingWave scaled = scaled_wave(facing_wave(a, b), factor);
    for (const FacingWave& wave : {direct, scaled}) {
      EXPECT_GE(wave.amplitude, 0.0);
      EXPECT_GE(wave.phase, -kTwoPi / 2.0);
      EXPECT_LE(wave.phase, kTwoPi);
      for (double x : {0.0, 1.0, 2.5, 4.0, 5.5}) {
        EXPECT_NEAR(wave.amplitude * std::sin(x + wave.phase),
                    factor * a * std::sin(x) + factor * b * std::cos(x),
                    1.2e-5 * std::abs(factor) * std::hypot(a, b) + 1e-12)
            << a << " " << b << " " << factor;
      }
    }
    EXPECT_NEAR(scaled.amplitude, direct.amplitude, 1e-14 * direct.amplitude);
    const double turn = std::remainder(scaled.phase - direct.phase, kTwoPi);
    EXPECT_NEAR(turn, 0.0, 1e-12) << a << " " << b << " " << factor;
  }
}

TEST(FrontFacingStrips, HoldEverySampleTheFloatTestKeepsAndLittleElse) {
  // The rasterizer's per-sample test, in float as it is there, for random rings of random
  // orientations: every sample it keeps must be inside the strips.
  std::mt19937 random(77);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    for (double major_radius : {kMinMajorRadius, 2.0, kMaxMajorRadius}) {
      for (int count : {4, 7, 136, 1000, 4096}) {
        const PristineCloud cloud(major_radius, {8, count});
        const double distance =
            projection == Projection::Perspective ? camera_distance(major_radius) : 0.0;
        for (int trial = 0; trial < 300; ++trial) {
          const Mat3 turn = rotation_zyx({angle(random), angle(random), angle(random)});
          const double theta = angle(random);
          const Vec3d radial = std::cos(theta) * turn.column(0) + std::sin(theta) * turn.column(1);
          const Vec3d axis = turn.column(2);
          const SampleStrips strips = projection == Projection::Perspective
                                          ? front_facing_strips(major_radius + distance * radial.z,
                                                                distance * axis.z, 1.0, count)
                                          : front_facing_strips(radial.z, axis.z, 0.0, count);
          const Vec3f u = to_float(radial), v = to_float(axis);
          const auto r = static_cast<float>(major_radius);
          const auto d = static_cast<float>(distance);
          int kept = 0;
          for (int j = 0; j < count; ++j) {
            const float s = cloud.sin_phi()[static_cast<std::size_t>(j)];
            const float c = cloud.cos_phi()[static_cast<std::size_t>(j)];
            if (float_facing(projection, u, v, s, c, r, d) <= 0.0F) {
              ++kept;
              ASSERT_TRUE(in_strips(strips, j)) << "sample " << j << " of " << count;
            }
          }
          // Padding is a few samples at each end, and the slack's share where the arc's ends are
          // shallow; no more.
          EXPECT_LE(strip_length(strips), std::min(count, kept + 8 + count / 50));
        }
      }
    }
  }
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// The brightest covered pixel among those `at(i)` gives for i in [0, count), as its index i.
template <typename At>
int brightest(const Raster& raster, int count, At at) {
  int best = -1;
  float light = -2.0F;
  for (int i = 0; i < count; ++i) {
    const auto [x, y] = at(i);
    if (raster.covered(x, y) && raster.illumination(x, y) > light) {
      light = raster.illumination(x, y);
      best = i;
    }
  }
  return best;
}

TEST(Render, ScreenXIsRightAndYIsUpAndTheHighlightFollowsTheLight) {
  // Face-on, lit from the front, each arm of the ring is brightest along its middle. Light from
  // above moves the highlight of both the upper and the lower arm up the screen (to smaller
  // rows); light from the right moves the highlight of both side arms right.
  const RasterGeometry geometry{160, 80, 2.0};
  const int cx = geometry.width / 2;
  const int cy = geometry.height / 2;
  const auto column = [&](int offset) { return [=](int i) { return std::pair{cx, offset + i}; }; };
  const auto row = [&](int offset) { return [=](int i) { return std::pair{offset + i, cy}; }; };
  for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    const Raster front = draw(2.0, projection, geometry, {}).raster;
    const Raster above = draw(2.0, projection, geometry, {}, normalized(Vec3d{0, 1, -1})).raster;
    const Raster right = draw(2.0, projection, geometry, {}, normalized(Vec3d{1, 0, -1})).raster;
    for (int start : {0, cy}) {  // upper arm, lower arm
      EXPECT_LT(brightest(above, cy, column(start)), brightest(front, cy, column(start)) - 1);
    }
    for (int start : {0, cx}) {  // left arm, right arm
      EXPECT_GT(brightest(right, cx, row(start)), brightest(front, cx, row(start)) + 1);
    }
  }
  // A quarter turn about x stands the ring on its edge for the viewer: a band wider than tall.
  const Bounds band =
      covered_bounds(draw(2.0, Projection::Orthographic, geometry, {kPi / 2, 0, 0}).raster);
  EXPECT_GT(band.right - band.left, 2 * 2 * (band.bottom - band.top));
}

TEST(Lighting, PresetsAreUnitAndTheFirstIsTheSeeds) {
  ASSERT_GE(light_presets().size(), 4U);
  EXPECT_EQ(light_presets().front().toward, kLightFromViewer);
  for (const LightPreset& preset : light_presets()) {
    EXPECT_NEAR(length(preset.toward), 1.0, 1e-12) << preset.name;
  }
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

using namespace testing;  // NOLINT: the shared checks

TEST(Lighting, WithoutAmbientOrSpecularItIsTheSeedsDotProduct) {
  const Vec3d normal = normalized(Vec3d{0.3, -0.4, -0.8});
  const Vec3d light = normalized(Vec3d{0.0, 1.0, -1.0});
  EXPECT_EQ(surface_brightness(normal, light, 0.0, 0.0), dot(normal, light));
  EXPECT_LT(surface_brightness(normal, Vec3d{0, 0, 1}, 0.0, 0.0), 0.0) << "faces away: negative";
}

TEST(Lighting, AmbientFillsFromTheViewerAndTheHighlightPeaksHalfway) {
  const Vec3d behind{0.0, 0.0, 1.0};
  // Lit from behind, a point facing the viewer gets the whole ambient fill, one at the rim none.
  EXPECT_NEAR(surface_brightness({0, 0, -1}, behind, 0.4, 0.0), 0.4, 1e-12);
  EXPECT_NEAR(surface_brightness({1, 0, 0}, behind, 0.4, 0.0), 0.0, 1e-12);
  // Lit from above-front, the highlight is where the normal halves the light and the view.
  const Vec3d above = normalized(Vec3d{0.0, 1.0, -1.0});
  const Vec3d halfway = half_vector(above);
  EXPECT_NEAR(length(halfway), 1.0, 1e-12);
  EXPECT_NEAR(dot(halfway, above), dot(halfway, kLightFromViewer), 1e-12);
  const double at_peak = surface_brightness(halfway, above, 0.0, 0.5);
  EXPECT_NEAR(at_peak, dot(halfway, above) + 0.5, 1e-12);
  const Vec3d beside = normalized(halfway + Vec3d{0.3, 0.0, 0.0});
  EXPECT_LT(surface_brightness(beside, above, 0.0, 0.5) - std::max(0.0, dot(beside, above)),
            0.5 * 0.5);
  EXPECT_EQ(half_vector(behind), Vec3d{}) << "no highlight to see from behind";
}

TEST(Lighting, TheFastPathShadesAsTheReferenceDoes) {
  const RasterGeometry geometry{120, 40, 2.0};
  const Vec3d light = normalized(Vec3d{-1.0, 1.0, -1.0});
  for (const EulerAngles& angles : test_orientations(6)) {
    const ScreenMapping mapping = fit_to_raster(2.0, Projection::Perspective, geometry);
    const PristineCloud cloud(2.0, automatic_sample_counts(2.0, mapping));
    const Scene scene{mapping, light, 0.3, 0.6};
    Raster fast(geometry), reference(geometry);
    rasterize(cloud, angles, scene, fast);
    rasterize_per_sample(cloud, angles, scene, reference);
    int compared = 0, different = 0;
    for (int y = 0; y < geometry.height; ++y) {
      for (int x = 0; x < geometry.width; ++x) {
        if (fast.covered(x, y) && reference.covered(x, y) &&
            std::abs(fast.depth(x, y) - reference.depth(x, y)) < 1e-4F) {
          ++compared;
          different += std::abs(fast.illumination(x, y) - reference.illumination(x, y)) > 1e-3F;
        }
      }
    }
    EXPECT_GT(compared, 1000);
    EXPECT_EQ(different, 0);
  }
}

TEST(Lighting, FromBehindTheAmbientFillShowsTheShape) {
  // The ambient a light from behind brings: brightest where the surface faces the viewer, dark at
  // the rims, so the picture is more than one flat shade.
  const RasterGeometry geometry{100, 30, 2.0};
  const int behind = find_light_preset(Vec3d{0, 0, 1});
  ASSERT_GE(behind, 0);
  const LightPreset& preset = light_presets()[static_cast<std::size_t>(behind)];
  const double ambient = light_ambient(preset.toward);
  EXPECT_EQ(ambient, kMostAmbient);
  const ScreenMapping mapping = fit_to_raster(2.0, Projection::Orthographic, geometry);
  const PristineCloud cloud(2.0, automatic_sample_counts(2.0, mapping));
  Raster raster(geometry);
  rasterize(cloud, {}, {mapping, preset.toward, ambient, 0.0}, raster);
  const float centre_of_tube =
      raster.illumination(static_cast<int>(mapping.center_x + 2.0 * mapping.scale_x), 15);
  EXPECT_NEAR(centre_of_tube, ambient, 0.02);
  const float near_rim =
      raster.illumination(static_cast<int>(mapping.center_x + 2.9 * mapping.scale_x), 15);
  EXPECT_LT(near_rim, 0.5F * centre_of_tube);
}

// Depth and light equal in every pixel.
bool same_picture(const Raster& a, const Raster& b) {
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (std::bit_cast<std::uint32_t>(a.depth(x, y)) !=
              std::bit_cast<std::uint32_t>(b.depth(x, y)) ||
          std::bit_cast<std::uint32_t>(a.illumination(x, y)) !=
              std::bit_cast<std::uint32_t>(b.illumination(x, y))) {
        return false;
      }
    }
  }
  return true;
}

// The grid rasterizer keeps its float copy of a grid for as long as the grid's revision is the
// same: a grid rebuilt in the same arrays under a new revision, or of revision 0, is drawn as it
// is now, as a rasterizer that never saw it draws it.
TEST(GridRasterizer, DrawsAGridRebuiltInPlaceAsItIsNow) {
  const RasterGeometry geometry{60, 20, 2.0};
  const Scene scene{fit_sphere_to_raster(1.0, Projection::Perspective, geometry)};
  const EulerAngles angles{0.3, 0.2, 0.1};
  for (const std::uint64_t revision : {std::uint64_t{0}, new_grid_revision()}) {
    SurfaceGrid grid;
    build_superquadric({1.0, 1.0}, 40, grid);
    grid.revision = revision;
    GridRasterizer kept;
    Raster first(geometry), again(geometry), fresh(geometry);
    first.clear();
    kept.draw(grid, true, angles, scene, first);
    build_superquadric({0.3, 0.3}, 40, grid);  // the same size: the same arrays
    grid.revision = revision == 0 ? 0 : new_grid_revision();
    again.clear();
    kept.draw(grid, true, angles, scene, again);
    fresh.clear();
    GridRasterizer().draw(grid, true, angles, scene, fresh);
    EXPECT_FALSE(same_picture(first, again)) << revision;
    EXPECT_TRUE(same_picture(again, fresh)) << revision;
  }
}

TEST(GridRasterizer, TheModelGivesEachGridItBuildsANewRevision) {
  DonutState start;
  start.shape = *find_surface("superquadric");
  Model model(start, {80, 24, 2.0});
  const std::uint64_t first = model.grid().revision;
  EXPECT_NE(first, 0u);
  model.change_main_parameter(1);
  EXPECT_NE(model.grid().revision, first);
  EXPECT_NE(model.grid().revision, 0u);
}

}  // namespace
}  // namespace donut
