// SPDX-License-Identifier: MIT
// The tubes and the strips (knot, spring, mobius, klein) checked like the torus, at pixel level
// in every mode: no holes and nothing drawn where the surface is not, the nearest surface winning,
// never clipped, and the fit filling the screen by the torus's rule.
//
// The references are independent of the grids the renderer draws:
// - A tube is every point within its radius of its centre curve, so a ray meets it where it
//   first comes that near the curve: TubeAroundPolyline, exact for a polyline of the curve. With
//   8192 segments on the knot (at p = q = 7 a chord is at most 0.015, on bends of radius at
//   least 0.8) and 1024 a turn on the spring, a chord is off the curve by at most h^2 k / 8 <
//   4e-5, under a thousandth of the smallest pixel here (about 0.06 units, the near side of the
//   narrowest strip in braille, in perspective).
// - The Moebius strip and the Klein bottle have no such distance, so the rays meet a
//   triangulation of the same parametrisation (mobius_point, klein_point), far finer than any
//   grid drawn: 1536 x 32 cells on the strip (its lines across are straight, so only its twist
//   bends a cell of 0.015 along by 0.094 across, off by about 1e-4) and 768 x 512 on the Klein
//   bottle (cells at most 0.03 along the figure eight, whose tightest bend has radius 1/8, and
//   0.045 around: off by at most 0.03^2 * 8 / 8 < 1e-3, a sixtieth of the smallest pixel). The
//   normal is the parametrisation's own at the (u, v) the ray meets, so the light is exact too.
// The sphere's roundness and the grid surfaces' own pixel tests are in surfaces_test.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "donut/frame/frame_renderer.hpp"
#include "donut/render/grid_rasterizer.hpp"
#include "donut/surface/tubes.hpp"
#include "parametric_raycast.hpp"
#include "render_checks.hpp"
#include "surface_checks.hpp"

namespace donut {
namespace {

using namespace testing;  // NOLINT: the shared checks

// A surface at the values tried.
struct Case {
  std::string name;
  SurfaceValues values;
};

void PrintTo(const Case& tried, std::ostream* out) {
  *out << tried.name << " " << tried.values[0] << ", " << tried.values[1] << ", "
       << tried.values[2];
}

// Its reference picture, in its own frame.

class Reference {
 public:
  explicit Reference(const Case& c) : surface_(build(c)) {}

  std::optional<LocalHit> nearest(const Ray& ray) const {
    return std::visit([&ray](const auto& s) { return s.nearest(ray); }, surface_);
  }

 private:
  using Surface = std::variant<TubeAroundPolyline, FineTriangulation>;

  static Surface build(const Case& c) {
    const SurfaceValues& v = c.values;
    if (c.name == "knot") {
      const KnotParams params{static_cast<int>(std::lround(v[0])),
                              static_cast<int>(std::lround(v[1])), v[2]};
      constexpr int kSegments = 8192;
      std::vector<Vec3d> curve;
      for (int k = 0; k <= kSegments; ++k) {
        curve.push_back(knot_curve_point(params, kTwoPi * (k % kSegments) / kSegments));
      }
      return TubeAroundPolyline(std::move(curve), params.tube_radius);
    }
    if (c.name == "spring") {
      // tubes.hpp's helix: `turns` turns of radius coil_radius rising `pitch` a turn, centred on
      // the origin, from (coil_radius, 0, -height / 2); its round caps are the tube's own ends.
      const SpringParams params{v[0], v[1], SpringParams{}.coil_radius, v[2]};
      const double end = kTwoPi * params.turns, rise = params.pitch / kTwoPi;
      const auto segments = static_cast<int>(std::ceil(1024 * params.turns));
      std::vector<Vec3d> curve;
      for (int k = 0; k <= segments; ++k) {
        const double t = end * k / segments;
        curve.push_back({params.coil_radius * std::cos(t), params.coil_radius * std::sin(t),
                         rise * (t - end / 2)});
      }
      return TubeAroundPolyline(std::move(curve), params.tube_radius);
    }
    if (c.name == "mobius") {
      const MobiusParams params{v[0]};
      return FineTriangulation([params](double u, double s) { return mobius_point(params, u, s); },
                               kTwoPi, -params.width / 2, params.width / 2, 1536, 32);
    }
    const KleinParams params{v[0]};
    return FineTriangulation([params](double u, double w) { return klein_point(params, u, w); },
                             kTwoPi, 0.0, kTwoPi, 768, 512);
  }

  Surface surface_;
};

// The defaults and the ends of the bounds.
std::vector<Case> cases() {
  return {
      {"knot", {2, 3, KnotParams{}.tube_radius}},
      {"knot", {3, 2, kKnotTubeRadiusMax}},
      {"knot", {1, 7, kKnotTubeRadiusMax}},  // the tightest bend
      {"knot", {2, 5, kKnotTubeRadiusMin}},
      {"spring", {SpringParams{}.turns, SpringParams{}.pitch, SpringParams{}.tube_radius}},
      {"spring", {kSpringTurnsMax, kSpringPitchMin, kSpringTubeRadiusMax}},  // turns touching
      {"spring", {kSpringTurnsMin, kSpringPitchMax, kSpringTubeRadiusMin}},
      {"mobius", {MobiusParams{}.width, 0, 0}},
      {"mobius", {kMobiusWidthMin, 0, 0}},
      {"mobius", {kMobiusWidthMax, 0, 0}},
      {"klein", {KleinParams{}.radius, 0, 0}},
      {"klein", {kKleinRadiusMin, 0, 0}},
      {"klein", {kKleinRadiusMax, 0, 0}},
  };
}

// The radius of the circle the fit keeps within the margin, in pixel widths.
double fitted_circle(const RasterGeometry& g) {
  return std::min(g.width / 2.0 - g.margin_x, (g.height / 2.0 - g.margin_y) * g.pixel_aspect);
}

class TubesAndStrips : public ::testing::TestWithParam<Case> {
 protected:
  Model model_of(CellGrid cells, RenderMode mode, Projection projection) const {
    return surface_model(row(GetParam().name), cells, mode, projection, {}, GetParam().values);
  }
  // The reference is built once a case, in the surface's frame, and turned with the model.
  const Reference& reference() {
    if (!reference_) {
      reference_ = std::make_unique<Reference>(GetParam());
    }
    return *reference_;
  }
  // In every mode at a few orientations: no holes, nothing drawn where no ray meets the
  // surface, and the depth and light the rays see.
  void expect_drawn_as_the_rays_see_it(Projection projection);
  auto cast_of(const Model& model) {
    return [&model, &surface = reference()](const Ray& ray) {
      return cast_turned(surface, ray, rotation_zyx(model.angles()), model.mapping());
    };
  }

 private:
  std::unique_ptr<Reference> reference_;
};

CellGrid cells_for(RenderMode mode) {
  return mode == RenderMode::Text ? CellGrid{80, 24, 2.0} : CellGrid{40, 12, 2.0};
}

void TubesAndStrips::expect_drawn_as_the_rays_see_it(Projection projection) {
  for (const ModeSpec& mode : render_modes()) {
    Model model = model_of(cells_for(mode.mode), mode.mode, projection);
    FrameRenderer renderer;
    for (const EulerAngles& angles : test_orientations(3)) {
      turn_to(model, angles);
      const Raster& raster = renderer.rasterize(model);
      const auto cast = cast_of(model);
      // Every other row in the sub-cell modes, as surfaces_test does, to keep them quick.
      const auto result = compare_raster_with_rays(raster, model.mapping(), cast, kLightFromViewer,
                                                   mode.mode == RenderMode::Text ? 1 : 2);
      const std::string where = describe_model(model);
      EXPECT_EQ(result.holes, 0) << where << " of " << result.must_cover;
      EXPECT_EQ(count_strays(raster, model.mapping(), cast), 0) << where;
      const int allowed = 2 + result.compared / 100;
      EXPECT_LE(result.wrong_depth, allowed) << where << " of " << result.compared;
      EXPECT_LE(result.wrong_light, allowed) << where << " of " << result.compared;
    }
  }
}

TEST_P(TubesAndStrips, NoHolesNoStraysAndTheNearestWinsInEveryModeInPerspective) {
  expect_drawn_as_the_rays_see_it(Projection::Perspective);
}

TEST_P(TubesAndStrips, NoHolesNoStraysAndTheNearestWinsInEveryModeOrthographic) {
  expect_drawn_as_the_rays_see_it(Projection::Orthographic);
}

// The closed tubes are drawn culled; drawn whole, their far side must still lose every pixel.
TEST_P(TubesAndStrips, WithoutCullingTheNearSideStillWins) {
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    Model model = model_of({60, 20, 2.0}, RenderMode::Text, projection);
    for (const EulerAngles& angles : test_orientations(3)) {
      turn_to(model, angles);
      Raster raster(model.viewport());
      raster.clear();
      GridRasterizer().draw(model.grid(), false, model.angles(), model.scene(), raster);
      const auto result =
          compare_raster_with_rays(raster, model.mapping(), cast_of(model), kLightFromViewer);
      const std::string where = describe_model(model);
      EXPECT_EQ(result.holes, 0) << where;
      EXPECT_LE(result.wrong_depth, 2 + result.compared / 100)
          << where << " of " << result.compared;
    }
  }
}

TEST_P(TubesAndStrips, NeverClippedAtAnyAngleInAnyMode) {
  for (const ModeSpec& mode : render_modes()) {
    for (const CellGrid cells : {CellGrid{20, 6, 2.0}, CellGrid{80, 24, 2.0}, CellGrid{37, 41, 2.0},
                                 CellGrid{80, 24, 1.0}}) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Model model = model_of(cells, mode.mode, projection);
        FrameRenderer renderer;
        for (const EulerAngles& angles : test_orientations(12)) {
          turn_to(model, angles);
          expect_within_the_margin(renderer.rasterize(model), model);
        }
      }
    }
  }
}

// The fit rule is the torus's for every shape: the bounding sphere, as the camera sees it, fills
// the screen less a cell's margin on every side (fit_sphere_to_raster), and every surface reaches
// its bounding sphere. So at its widest orientation each picture reaches the circle the fit keeps
// within the margin, within a pixel, and none goes past it, as the torus does. A sphere is that
// wide at every orientation; a torus only turned the right way (face-on in perspective it is 13%
// smaller: its rim is on the sphere's equator, not on the silhouette the camera sees), which is
// why a sphere looks larger.
void expect_the_fit_reached(Model& model, int orientations) {
  const RasterGeometry g = model.viewport();
  FrameRenderer renderer;
  double widest = 0.0;  // pixel centres from the centre, in pixel widths
  for (const EulerAngles& angles : test_orientations(orientations)) {
    turn_to(model, angles);
    const Raster& raster = renderer.rasterize(model);
    for (int y = 0; y < raster.height(); ++y) {
      for (int x = 0; x < raster.width(); ++x) {
        if (raster.covered(x, y)) {
          widest = std::max(widest, std::hypot(x + 0.5 - g.width / 2.0,
                                               (y + 0.5 - g.height / 2.0) * g.pixel_aspect));
        }
      }
    }
  }
  // A pixel's centre is within half its diagonal of the samples in it.
  const double pixel = std::hypot(1.0, g.pixel_aspect);
  EXPECT_LE(widest, fitted_circle(g) + pixel / 2) << describe_model(model);
  EXPECT_GE(widest, fitted_circle(g) - pixel) << describe_model(model);
}

TEST_P(TubesAndStrips, TheFitFillsTheScreenAsTheTorussDoes) {
  for (const ModeSpec& mode : render_modes()) {
    for (const CellGrid cells : {CellGrid{80, 24, 2.0}, CellGrid{40, 60, 2.0}}) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Model model = model_of(cells, mode.mode, projection);
        expect_the_fit_reached(model, 24);
      }
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& tried) {
  std::string name = tried.param.name;
  name += std::to_string(tried.index);
  return name;
}

INSTANTIATE_TEST_SUITE_P(Surfaces, TubesAndStrips, ::testing::ValuesIn(cases()), case_name);

// Every row of the table, the torus too, on the screen of the review that found the sphere
// larger than the torus (100 x 30).
TEST(SurfaceFit, EveryShapeReachesTheFittedCircleAtItsWidestAndNoneGoesPast) {
  for (const RenderMode mode : {RenderMode::Text, RenderMode::Braille}) {
    for (std::size_t shape = 0; shape < surface_table().size(); ++shape) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Model model = surface_model(shape, {100, 30, 2.0}, mode, projection, {});
        expect_the_fit_reached(model, 60);
      }
    }
  }
}

}  // namespace
}  // namespace donut
