// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/colour/tone.hpp"
#include "donut/math/rotation.hpp"
#include "donut/render/rasterizer.hpp"
#include "donut/render/shadow_map.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/sampling.hpp"
#include "raycast.hpp"
#include "render_checks.hpp"

namespace donut {
namespace {

using namespace testing;  // NOLINT: the shared checks

constexpr double kRadius = 2.0;

// What ray casting says of each pixel: -1 not compared, 0 lit, 1 in shadow; the normal seen.
struct TruePicture {
  std::vector<int> shadowed;
  std::vector<Vec3d> normal;
  std::vector<Vec3d> point;
};

// Through each pixel's centre: the point seen, and whether the ray from it to the light meets
// the torus; a point that faces away from the light is in its own shadow, the ray going
// straight in (the edge of that shadow is the terminator, n . L = 0).
TruePicture cast_shadows_by_rays(const Picture& picture, const EulerAngles& angles, Vec3d light) {
  const Mat3 turn = rotation_zyx(angles);
  const Raster& raster = picture.raster;
  const std::size_t pixels = raster.spare_pixel();  // the raster's pixels, the spare one aside
  TruePicture truth{std::vector<int>(pixels, -1), std::vector<Vec3d>(pixels),
                    std::vector<Vec3d>(pixels)};
  for (int y = 0; y < raster.height(); ++y) {
    for (int x = 0; x < raster.width(); ++x) {
      const Ray ray = picture.mapping.ray_through(x + 0.5, y + 0.5);
      const auto hit = cast(ray, turn, kRadius, picture.mapping);
      if (!hit || !raster.covered(x, y) ||
          std::abs(static_cast<double>(raster.depth(x, y)) - hit->depth) > 0.3) {
        continue;  // nothing there, or a silhouette where the pixel shows another surface
      }
      const std::size_t at = raster.index(x, y);
      truth.normal[at] = hit->normal;
      if (dot(hit->normal, light) <= 0.0) {
        truth.shadowed[at] = 1;
        continue;
      }
      const double z = picture.mapping.projection == Projection::Perspective
                           ? hit->depth - picture.mapping.camera_distance
                           : hit->depth;
      const Vec3d point = ray.origin + ((z - ray.origin.z) / ray.direction.z) * ray.direction;
      truth.point[at] = point;
      const Ray to_light{point + 1e-6 * hit->normal, light};
      truth.shadowed[at] = cast(to_light, turn, kRadius, picture.mapping) ? 1 : 0;
    }
  }
  return truth;
}

// The share of the light beyond the fill that reaches each pixel, from the same picture drawn
// with and without shadows under the seed's plain light (no fill): -1 where nothing is lit.
std::vector<float> light_reaching(const Picture& picture, const EulerAngles& angles, Vec3d light) {
  Scene scene{picture.mapping, light};
  Raster lit(picture.raster.geometry());
  Raster shadowed(picture.raster.geometry());
  Rasterizer rasterizer;
  rasterizer.draw(picture.cloud, angles, scene, lit);
  scene.shadows = true;
  rasterizer.draw(picture.cloud, angles, scene, shadowed);
  std::vector<float> share(lit.spare_pixel(), -1.0F);  // per pixel, the spare one aside
  for (int y = 0; y < lit.height(); ++y) {
    for (int x = 0; x < lit.width(); ++x) {
      if (lit.covered(x, y) && lit.illumination(x, y) > 0.0F) {
        share[lit.index(x, y)] = shadowed.illumination(x, y) / lit.illumination(x, y);
      }
    }
  }
  return share;
}

struct ShadowComparison {
  int compared = 0;
  int shadowed = 0;  // by the rays
  int edge = 0;      // neighbours, across or down, on either side of the rays' edge
  int at_edge = 0;   // disagree, with the rays' edge within a pixel
  int wrong = 0;     // disagree, away from any edge
  int wrong_depth = 0;
};

ShadowComparison compare(const Picture& picture, const EulerAngles& angles, Vec3d light) {
  const TruePicture truth = cast_shadows_by_rays(picture, angles, light);
  const std::vector<float> share = light_reaching(picture, angles, light);
  const Raster& raster = picture.raster;
  ShadowComparison result;
  for (int y = 0; y < raster.height(); ++y) {
    for (int x = 0; x < raster.width(); ++x) {
      const std::size_t at = raster.index(x, y);
      if (truth.shadowed[at] < 0) {
        continue;
      }
      ++result.compared;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
        const int nx = x + dx, ny = y + dy;
        const int next =
            nx < raster.width() && ny < raster.height() ? truth.shadowed[raster.index(nx, ny)] : -1;
        result.edge += next >= 0 && next != truth.shadowed[at] ? 1 : 0;
      }
      // No light drawn beyond the fill is the drawing's shadow too.
      const int drawn = share[at] < 0.5F ? 1 : 0;
      const bool facing_light = dot(truth.normal[at], light) > 0.0;
      result.shadowed += facing_light ? truth.shadowed[at] : 0;
      if (drawn == truth.shadowed[at]) {
        continue;
      }
      // Within a pixel of the rays' edge: a neighbour the rays see as drawn here.
      bool near_edge = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          near_edge |= nx >= 0 && ny >= 0 && nx < raster.width() && ny < raster.height() &&
                       truth.shadowed[raster.index(nx, ny)] == drawn;
        }
      }
      ++(near_edge ? result.at_edge : result.wrong);
    }
  }
  return result;
}

struct ShadowCase {
  Projection projection;
  RasterGeometry geometry;
  EulerAngles angles;
  Vec3d light;
};

// A donut seen from a little above its plane, lit from the side and low: the near side of the
// ring throws its shadow across the hole onto the inside of the far side.
const EulerAngles kTiltedUp{0.7, 0.0, 0.0};

// 15 degrees above the donut's plane, on the side it shows the viewer, from the right.
Vec3d low_side_light() {
  const Vec3d axis = rotation_zyx(kTiltedUp).column(2);
  const Vec3d up = axis.z < 0.0 ? axis : -1.0 * axis;  // the side the viewer sees
  const Vec3d right{1.0, 0.0, -0.5};
  const Vec3d flat = normalized(right - dot(right, up) * up);
  return normalized(std::cos(0.26) * flat + std::sin(0.26) * up);
}
const Vec3d kLowSideLight = low_side_light();

TEST(Shadows, APointIsInShadowExactlyWhenTheRayToTheLightMeetsTheTorus) {
  std::vector<ShadowCase> cases = {
      {Projection::Perspective, {120, 40, 2.0}, kTiltedUp, kLowSideLight},
      {Projection::Orthographic, {120, 40, 2.0}, kTiltedUp, kLowSideLight},
      {Projection::Perspective, {100, 100, 1.0}, kTiltedUp, kLowSideLight},
  };
  const std::vector<Vec3d> lights = {normalized(Vec3d{0.0, 1.0, -1.0}),
                                     normalized(Vec3d{-1.0, 1.0, -1.0}),
                                     normalized(Vec3d{1.0, 0.0, -0.4}), Vec3d{0.0, 0.0, -1.0}};
  const std::vector<EulerAngles> angles = test_orientations(6);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    cases.push_back({i % 2 == 0 ? Projection::Perspective : Projection::Orthographic,
                     {100, 60, 1.0},
                     angles[i],
                     lights[i % lights.size()]});
  }
  for (const ShadowCase& c : cases) {
    const Picture picture = draw(kRadius, c.projection, c.geometry, c.angles, c.light);
    const ShadowComparison result = compare(picture, c.angles, c.light);
    const std::string where = describe(kRadius, c.projection, c.geometry, c.angles) + " light " +
                              std::to_string(c.light.x) + "," + std::to_string(c.light.y) + "," +
                              std::to_string(c.light.z);
    EXPECT_GT(result.compared, 300) << where;
    EXPECT_EQ(result.wrong, 0) << where << ": " << result.at_edge << " at the edge";
    // Along the edge, not a band about it.
    EXPECT_LE(result.at_edge, result.edge) << where;
  }
}

TEST(Shadows, ALowLightShadowsTheInnerRing) {
  for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    const RasterGeometry geometry{160, 50, 2.0};
    const Picture picture = draw(kRadius, projection, geometry, kTiltedUp, kLowSideLight);
    const ShadowComparison result = compare(picture, kTiltedUp, kLowSideLight);
    // A real shadowed area, not a few pixels along the edge.
    EXPECT_GT(result.shadowed, result.compared / 40);
    EXPECT_GT(result.shadowed, 60);
    EXPECT_EQ(result.wrong, 0);
    // And it lies on the inside of the ring, nearer the axis than the tube's middle circle.
    const TruePicture truth = cast_shadows_by_rays(picture, kTiltedUp, kLowSideLight);
    const Mat3 back = transposed(rotation_zyx(kTiltedUp));
    int inside = 0;
    for (std::size_t at = 0; at < truth.shadowed.size(); ++at) {
      const Vec3d point = back * truth.point[at];  // in the torus's frame
      inside += truth.shadowed[at] == 1 && dot(truth.normal[at], kLowSideLight) > 0.0 &&
                        std::hypot(point.x, point.y) < kRadius
                    ? 1
                    : 0;
    }
    EXPECT_GT(inside, result.shadowed * 9 / 10);
  }
}

TEST(Shadows, TheShadowedPartKeepsTheFillOnly) {
  const RasterGeometry geometry{200, 60, 2.0};
  const Picture picture =
      draw(kRadius, Projection::Perspective, geometry, kTiltedUp, kLowSideLight);
  const TruePicture truth = cast_shadows_by_rays(picture, kTiltedUp, kLowSideLight);
  constexpr double kAmbient = 0.3;
  const Scene scene{picture.mapping, kLowSideLight, kAmbient, 0.5, true};
  Raster raster(geometry);
  Rasterizer().draw(picture.cloud, kTiltedUp, scene, raster);
  int deep = 0;
  for (int y = 1; y + 1 < geometry.height; ++y) {
    for (int x = 1; x + 1 < geometry.width; ++x) {
      bool all_shadowed = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const int nx = std::clamp(x + dx, 0, geometry.width - 1);
          const int ny = std::clamp(y + dy, 0, geometry.height - 1);
          all_shadowed &= truth.shadowed[raster.index(nx, ny)] == 1;
        }
      }
      if (!all_shadowed || dot(truth.normal[raster.index(x, y)], kLowSideLight) <= 0.0) {
        continue;  // not in a cast shadow, or dark anyway
      }
      ++deep;
      const double fill = kAmbient * std::max(0.0, -truth.normal[raster.index(x, y)].z);
      EXPECT_NEAR(raster.illumination(x, y), fill, 0.03) << x << "," << y;
    }
  }
  EXPECT_GT(deep, 20);
}

// How many pixels change between lit and shadowed when the donut turns by `step`.
int shadow_changes(const RasterGeometry& geometry, const EulerAngles& angles, double step,
                   int& shadowed) {
  const Picture before = draw(kRadius, Projection::Perspective, geometry, angles, kLowSideLight);
  const EulerAngles turned{angles.alpha + step, angles.beta + step / 2, angles.gamma};
  const Picture after = draw(kRadius, Projection::Perspective, geometry, turned, kLowSideLight);
  const std::vector<float> share_before = light_reaching(before, angles, kLowSideLight);
  const std::vector<float> share_after = light_reaching(after, turned, kLowSideLight);
  int changes = 0;
  shadowed = 0;
  for (std::size_t at = 0; at < share_before.size(); ++at) {
    if (share_before[at] < 0.0F || share_after[at] < 0.0F ||
        std::abs(before.raster.depth_data()[at] - after.raster.depth_data()[at]) > 0.05F) {
      continue;
    }
    shadowed += share_before[at] < 0.5F ? 1 : 0;
    changes += (share_before[at] < 0.5F) != (share_after[at] < 0.5F) ? 1 : 0;
  }
  return changes;
}

TEST(Shadows, DoNotFlickerAsTheDonutTurnsATinyAngle) {
  // A thousandth of a radian moves the surface a fraction of a pixel: only pixels the edge
  // passes over may change, and they are a thin line of the shadow, however the texels fall.
  const RasterGeometry geometry{200, 120, 1.0};
  int changes = 0, shadowed = 0;
  for (int frame = 0; frame < 8; ++frame) {
    const EulerAngles angles{kTiltedUp.alpha + 0.01 * frame, 0.013 * frame, 0.0};
    int shadowed_here = 0;
    changes += shadow_changes(geometry, angles, 1e-3, shadowed_here);
    EXPECT_GT(shadowed_here, 150) << "frame " << frame;
    shadowed += shadowed_here;
  }
  EXPECT_LE(changes, shadowed / 100) << changes << " of " << shadowed;
}

TEST(Shadows, TheMapHasNoHolesWhereTheSamplesAreSparse) {
  // At a low density the samples lie further apart than a pixel: the texels grow with them, so
  // light does not leak through the occluder.
  const RasterGeometry geometry{160, 50, 2.0};
  const ScreenMapping mapping = fit_to_raster(kRadius, Projection::Perspective, geometry);
  const SampleCounts counts = scaled_counts(automatic_sample_counts(kRadius, mapping), 0.4);
  Picture picture{mapping, PristineCloud(kRadius, counts), Raster(geometry)};
  rasterize(picture.cloud, kTiltedUp, {mapping, kLowSideLight}, picture.raster);
  const ShadowComparison result = compare(picture, kTiltedUp, kLowSideLight);
  EXPECT_GT(result.shadowed, 60);
  EXPECT_LE(result.wrong, result.shadowed / 100);
}

TEST(Shadows, OnByDefaultWithAPaletteAndOffInMonochrome) {
  DonutState start;
  EXPECT_FALSE(Model(start, {80, 24, 2.0}).scene().shadows);
  start.palette = kPaletteOff + 1;
  EXPECT_TRUE(Model(start, {80, 24, 2.0}).scene().shadows);
  start.shadows = false;
  EXPECT_FALSE(Model(start, {80, 24, 2.0}).scene().shadows);
  start.palette = kPaletteOff;
  start.shadows = true;
  EXPECT_TRUE(Model(start, {80, 24, 2.0}).scene().shadows);
}

TEST(Shadows, TheToggleFlipsWhatThePaletteChoseAndResetRestoresIt) {
  DonutState start;
  start.palette = kPaletteOff + 1;
  Model model(start, {80, 24, 2.0});
  model.toggle_shadows();
  EXPECT_FALSE(model.shadows());
  model.cycle_palette(1);  // the palette no longer decides
  EXPECT_FALSE(model.shadows());
  model.toggle_shadows();
  EXPECT_TRUE(model.shadows());
  model.toggle_shadows();
  model.reset();
  EXPECT_TRUE(model.shadows());
  EXPECT_FALSE(model.state().shadows.has_value());
}

// The share of the torus's visible pixels that show the palette's darkest colour (24-bit: the
// first of kDirectLevels), in colour with the shadows on, lit from `toward` at `angles`.
double darkest_share(Vec3d toward, const EulerAngles& angles) {
  DonutState start;
  start.light = find_light_preset(toward);
  start.toward_light = toward;
  start.palette = find_palette("amber");
  start.mode = RenderMode::Half;
  start.angles = angles;
  const Model model(start, {100, 30, 2.0});
  Raster raster(model.viewport());
  Rasterizer().draw(model.cloud(), model.angles(), model.scene(), raster);
  int covered = 0, darkest = 0;
  for (int y = 0; y < raster.height(); ++y) {
    for (int x = 0; x < raster.width(); ++x) {
      if (raster.covered(x, y)) {
        ++covered;
        darkest += palette_level(perceived_shade(raster.illumination(x, y)), kDirectLevels) == 0;
      }
    }
  }
  return static_cast<double>(darkest) / std::max(covered, 1);
}

TEST(Lighting, EveryLightShowsTheShapeOverMostOfTheTorus) {
  // The darkest colour is flat: no form shows in it. It takes intensities below about 0.013;
  // with the fill a light brings (at least 0.13 for the presets but the front one) that is
  // where n . V < 0.1, the rim turning away from the viewer, about 1% of the visible surface
  // (the share of a sphere's disc with n . V < c is c^2); the bound leaves room for the torus's
  // inner rims. Before the fill, the side lights left 36% to 60% of the torus in it (the side
  // facing away and the shadows), at worst over these orientations.
  std::vector<Vec3d> lights;
  for (const LightPreset& preset : light_presets()) {
    lights.push_back(preset.toward);
  }
  // And where the l key's orbit or --light X,Y,Z may put it: low on the left, behind and above.
  lights.push_back(normalized(Vec3d{-1.0, -0.3, 0.2}));
  lights.push_back(normalized(Vec3d{0.3, 1.0, 0.6}));
  for (const Vec3d& light : lights) {
    double worst = 0.0;
    for (const EulerAngles& angles : test_orientations(12)) {
      worst = std::max(worst, darkest_share(light, angles));
    }
    EXPECT_LT(worst, 0.05) << light.x << "," << light.y << "," << light.z;
  }
}

TEST(ShadowMap, AnOccluderShadowsWhatIsBehindItAlongTheLight) {
  ShadowMap map;
  const Vec3d light{0.0, 1.0, 0.0};
  map.begin(light, 3.0, 0.1, 0.1);
  for (int i = -5; i <= 5; ++i) {
    for (int j = -5; j <= 5; ++j) {
      map.add({0.05F * static_cast<float>(i), 1.0F, 0.05F * static_cast<float>(j)});
    }
  }
  EXPECT_EQ(map.light_reaching({0.0F, -1.0F, 0.0F}), 0.0F);  // below it
  EXPECT_EQ(map.light_reaching({0.0F, 2.0F, 0.0F}), 1.0F);   // above it
  EXPECT_EQ(map.light_reaching({1.0F, -1.0F, 0.0F}), 1.0F);  // beside it
  // Across the edge the light rises smoothly.
  float previous = 0.0F;
  for (float x = 0.0F; x < 0.6F; x += 0.01F) {
    const float share = map.light_reaching({x, -1.0F, 0.0F});
    EXPECT_GE(share, previous);
    previous = share;
  }
  EXPECT_EQ(previous, 1.0F);
  EXPECT_EQ(map.light_reaching({0.0F, 50.0F, 0.0F}), 1.0F);  // outside the bound
}

}  // namespace
}  // namespace donut
