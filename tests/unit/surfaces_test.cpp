// SPDX-License-Identifier: MIT
// The surface table and the surfaces other than the torus, at pixel level in every mode: no holes
// and the nearest surface winning against exact ray casting, never clipped, a sphere round on
// screen, the fit filling the screen as the torus's does, the grid untouched by rotation and a
// change of shape never a blank frame.

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "donut/frame/frame_renderer.hpp"
#include "donut/render/grid_rasterizer.hpp"
#include "donut/scene/model.hpp"
#include "donut/surface/solids.hpp"
#include "donut/surface/surface_table.hpp"
#include "render_checks.hpp"
#include "surface_checks.hpp"

namespace donut {
namespace {

using namespace testing;  // NOLINT: the shared checks

// The exact picture of the model's surface: the sphere or a superquadric (the grid surfaces here).
struct ModelSurfaceCast {
  explicit ModelSurfaceCast(const Model& drawn)
      : model(drawn),
        values(drawn.surface_values()),
        sphere(drawn.surface().name == "sphere"),
        radius(sphere ? 1.0 : superquadric_extent({values[0], values[1]}).bounding_radius) {}

  std::optional<RayHit> operator()(const Ray& ray) const {
    if (sphere) {
      return cast_sphere(ray, model.mapping());
    }
    return cast_superquadric(ray, rotation_zyx(model.angles()), {values[0], values[1]}, radius,
                             model.mapping());
  }

  const Model& model;
  SurfaceValues values;
  bool sphere;
  double radius;
};

// The grid surfaces at the values the pixel tests try: the defaults and the ends of the bounds.
std::vector<std::pair<std::size_t, SurfaceValues>> grid_surfaces_to_try() {
  std::vector<std::pair<std::size_t, SurfaceValues>> tried;
  tried.emplace_back(row("sphere"), SurfaceValues{});
  const std::size_t superquadric = row("superquadric");
  const SurfaceSpec& spec = surface_table()[superquadric];
  tried.emplace_back(superquadric, spec.default_values());
  tried.emplace_back(superquadric, SurfaceValues{spec.parameters[0].low, spec.parameters[1].high});
  tried.emplace_back(superquadric, SurfaceValues{1.0, spec.parameters[1].low});
  return tried;
}

TEST(SurfaceTable, RowsAreNamedOnceWithDefaultsWithinTheirBounds) {
  std::set<std::string_view> names;
  ASSERT_GE(surface_table().size(), 3U);
  EXPECT_EQ(surface_table()[0].name, "torus");  // the start, and the fast path
  for (std::size_t i = 0; i < surface_table().size(); ++i) {
    const SurfaceSpec& spec = surface_table()[i];
    EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
    EXPECT_EQ(find_surface(spec.name), i);
    EXPECT_LE(spec.parameter_count, kMaxSurfaceParameters);
    for (std::size_t k = 0; k < spec.parameter_count; ++k) {
      const SurfaceParameter& p = spec.parameters[k];
      EXPECT_LT(p.low, p.high) << spec.name << " " << p.key;
      EXPECT_GE(p.default_value, p.low) << spec.name << " " << p.key;
      EXPECT_LE(p.default_value, p.high) << spec.name << " " << p.key;
      EXPECT_GT(p.step, 0.0) << spec.name << " " << p.key;
      EXPECT_FALSE(p.label.empty());
    }
    EXPECT_EQ(spec.clamped(SurfaceValues{1e9, 1e9, 1e9})[0],
              spec.parameter_count > 0 ? spec.parameters[0].high : 1e9);
  }
  EXPECT_EQ(find_surface("teapot"), std::nullopt);
  EXPECT_NE(surface_names().find("sphere"), std::string::npos);
}

// Every row's grid, at its defaults and bounds: the counts asked for or more, unit normals, every
// point within the bounding radius and some on it.
TEST(SurfaceTable, GridsHoldTheirCountsAndStayWithinTheBoundingRadius) {
  for (const SurfaceSpec& spec : surface_table()) {
    std::vector<SurfaceValues> tried = {spec.default_values()};
    SurfaceValues low{}, high{};
    for (std::size_t k = 0; k < spec.parameter_count; ++k) {
      low[k] = spec.parameters[k].low;
      high[k] = spec.parameters[k].high;
    }
    tried.push_back(low);
    tried.push_back(high);
    for (const SurfaceValues& values : tried) {
      const SurfaceExtent extent = spec.extent(values);
      SurfaceGrid grid;
      spec.build(values, 120, 40, grid);
      ASSERT_GE(grid.u_count, 120) << spec.name;
      ASSERT_GE(grid.v_count, 40) << spec.name;
      ASSERT_EQ(grid.points.size(), static_cast<std::size_t>(grid.u_count * grid.v_count));
      ASSERT_EQ(grid.normals.size(), grid.points.size());
      double farthest = 0.0;
      for (std::size_t k = 0; k < grid.points.size(); ++k) {
        EXPECT_NEAR(length(grid.normals[k]), 1.0, 1e-9) << spec.name;
        farthest = std::max(farthest, length(grid.points[k]));
      }
      EXPECT_LE(farthest, extent.bounding_radius * (1.0 + 1e-9)) << spec.name;
      EXPECT_GE(farthest, extent.bounding_radius * 0.95) << spec.name;
      EXPECT_GT(extent.u_length, 0.0);
      EXPECT_GT(extent.v_length, 0.0);
    }
  }
}

// No pole where samples crowd: every sample's nearest grid neighbours are within a factor 2 of
// the widest spacing, and none further than the extent promises.
TEST(SurfaceTable, TheSphereIsSampledEvenly) {
  constexpr int kSide = 64;
  SurfaceGrid grid;
  build_sphere(kSide, grid);
  const double promised = sphere_extent().v_length / kSide;
  double widest = 0.0, narrowest = 1e9;
  for (int face = 0; face < 6; ++face) {
    for (int i = 0; i + 1 < kSide; ++i) {
      for (int j = 0; j + 1 < kSide; ++j) {
        const auto at = [&](int a, int b) {
          return grid.points[static_cast<std::size_t>((face * kSide + a) * kSide + b)];
        };
        for (const double gap :
             {length(at(i + 1, j) - at(i, j)), length(at(i, j + 1) - at(i, j))}) {
          widest = std::max(widest, gap);
          narrowest = std::min(narrowest, gap);
        }
      }
    }
  }
  EXPECT_LE(widest, promised * 1.0001);
  EXPECT_GE(narrowest, widest / 2.0);
}

TEST(Surfaces, NoHolesNoStraysAndTheNearestWinsAgainstExactRayCastingInEveryMode) {
  for (const ModeSpec& mode : render_modes()) {
    const CellGrid cells =
        mode.mode == RenderMode::Text ? CellGrid{80, 24, 2.0} : CellGrid{40, 12, 2.0};
    for (const auto& [shape, values] : grid_surfaces_to_try()) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Model model = surface_model(shape, cells, mode.mode, projection, {}, values);
        FrameRenderer renderer;
        for (const EulerAngles& angles : test_orientations(2)) {
          turn_to(model, angles);
          const Raster& raster = renderer.rasterize(model);
          const auto result =
              compare_raster_with_rays(raster, model.mapping(), ModelSurfaceCast(model),
                                       kLightFromViewer, mode.mode == RenderMode::Text ? 1 : 2);
          const std::string where = describe_model(model);
          EXPECT_GT(result.must_cover, 20) << where;
          expect_as_the_rays_see(result, where);
          EXPECT_EQ(count_strays(raster, model.mapping(), ModelSurfaceCast(model)), 0) << where;
        }
      }
    }
  }
}

// Drawn without culling, a closed surface's far side is drawn too: the near side must still win
// every pixel, as the ray sees it.
TEST(Surfaces, WithoutCullingTheNearSideStillWins) {
  for (const auto& [shape, values] : grid_surfaces_to_try()) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      for (const EulerAngles& angles : test_orientations(2)) {
        const Model model =
            surface_model(shape, {50, 16, 2.0}, RenderMode::Text, projection, angles, values);
        Raster raster(model.viewport());
        raster.clear();
        GridRasterizer().draw(model.grid(), false, model.angles(), model.scene(), raster);
        const auto result = compare_raster_with_rays(raster, model.mapping(),
                                                     ModelSurfaceCast(model), kLightFromViewer);
        const std::string where = describe_model(model);
        EXPECT_EQ(result.holes, 0) << where;
        EXPECT_LE(result.wrong_depth, 2 + result.compared / 100)
            << where << " of " << result.compared;
      }
    }
  }
}

// A sample facing away: culled, it is not drawn; two-sided, it is lit as if it faced the viewer.
TEST(Surfaces, OneSidedSurfacesAreLitOnTheSideTheViewerSees) {
  SurfaceGrid grid;
  grid.u_count = grid.v_count = 1;
  grid.points = {{0.0, 0.0, 0.0}};
  grid.normals = {{0.0, 0.0, 1.0}};  // away from the viewer, who looks along +z
  const RasterGeometry geometry{20, 10, 2.0};
  const Scene scene{fit_sphere_to_raster(1.0, Projection::Orthographic, geometry)};
  Raster culled(geometry), two_sided(geometry);
  culled.clear();
  two_sided.clear();
  GridRasterizer rasterizer;
  rasterizer.draw(grid, true, {}, scene, culled);
  rasterizer.draw(grid, false, {}, scene, two_sided);
  EXPECT_EQ(covered_bounds(culled).bottom, -1);
  ASSERT_TRUE(two_sided.covered(10, 5));
  EXPECT_FLOAT_EQ(two_sided.illumination(10, 5), 1.0F);  // the seed's light is the viewer's
}

TEST(Surfaces, NeverClippedAtAnyAngleInAnyMode) {
  for (const ModeSpec& mode : render_modes()) {
    for (const CellGrid cells : {CellGrid{20, 6, 2.0}, CellGrid{80, 24, 2.0}, CellGrid{37, 41, 2.0},
                                 CellGrid{80, 24, 1.0}}) {
      for (const auto& [shape, values] : grid_surfaces_to_try()) {
        for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
          Model model = surface_model(shape, cells, mode.mode, projection, {}, values);
          FrameRenderer renderer;
          for (const EulerAngles& angles : test_orientations(12)) {
            turn_to(model, angles);
            expect_within_the_margin(renderer.rasterize(model), model);
          }
        }
      }
    }
  }
}

// The sphere's outline is a circle: as wide as it is tall on screen, within a pixel each way.
TEST(Surfaces, TheSphereIsRoundOnScreenInEveryMode) {
  for (const ModeSpec& mode : render_modes()) {
    for (const CellGrid cells :
         {CellGrid{80, 24, 2.0}, CellGrid{60, 40, 1.0}, CellGrid{90, 24, 2.5}}) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const Model model =
            surface_model(row("sphere"), cells, mode.mode, projection, {0.3, 1.1, 0.2});
        FrameRenderer renderer;
        const Bounds box = covered_bounds(renderer.rasterize(model));
        const double aspect = model.viewport().pixel_aspect;
        const double across = box.right - box.left + 1.0;
        const double down = (box.bottom - box.top + 1.0) * aspect;
        EXPECT_NEAR(across, down, 1.0 + aspect) << describe_model(model);
        // And centred.
        EXPECT_NEAR((box.left + box.right + 1) / 2.0, model.viewport().width / 2.0, 1.0);
      }
    }
  }
}

// As the torus does face-on (render_test's FillsMostOfTheScreenFaceOn), each surface fills most
// of the screen the long way, at every orientation.
TEST(Surfaces, TheFitFillsTheScreenAsTheTorussDoes) {
  for (const ModeSpec& mode : render_modes()) {
    for (const CellGrid cells :
         {CellGrid{40, 12, 2.0}, CellGrid{80, 24, 2.0}, CellGrid{40, 60, 2.0}}) {
      for (const auto& [shape, values] : grid_surfaces_to_try()) {
        for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
          Model model = surface_model(shape, cells, mode.mode, projection, {}, values);
          FrameRenderer renderer;
          for (const EulerAngles& angles : test_orientations(4)) {
            turn_to(model, angles);
            const Bounds box = covered_bounds(renderer.rasterize(model));
            const RasterGeometry g = model.viewport();
            const double down = (box.bottom - box.top + 1.0) / g.height;
            const double across = (box.right - box.left + 1.0) / g.width;
            EXPECT_GE(std::max(down, across), 0.55) << describe_model(model);
          }
        }
      }
    }
  }
}

// The grid is sampled once per parameter change; rotation never touches it, and the angle totals
// after a million frames are the direct product of rate and time.
// Every sample of a grid is kept whole: on the largest screen, at the highest density, at most
// kMaxGridSamples of them (the memory the man page promises).
TEST(Surfaces, TheLargestScreenKeepsTheGridWithinItsLimit) {
  for (const char* name : {"sphere", "klein"}) {
    DonutState start;
    start.shape = row(name);
    start.mode = RenderMode::Braille;
    Model model(start, {1000, 250, 2.0});
    EXPECT_LE(model.sample_counts().total(), kMaxGridSamples) << name;
    EXPECT_LE(model.grid().points.size(), static_cast<std::size_t>(kMaxGridSamples)) << name;
    model.scale_density(8.0);
    EXPECT_LE(model.grid().points.size(), static_cast<std::size_t>(kMaxGridSamples)) << name;
  }
}

TEST(Surfaces, TheGridIsUntouchedByRotationAndTheAnglesDoNotDrift) {
  DonutState start;
  start.shape = row("superquadric");
  start.angles = {0.1, 0.2, 0.3};
  Model model(start, {80, 24, 2.0});
  const SurfaceGrid pristine = model.grid();
  constexpr int kSteps = 1'000'000;
  const double dt = 1.0 / 30.0;
  for (int i = 0; i < kSteps; ++i) {
    model.advance(dt);
  }
  const double seconds = kSteps * dt;
  const AngularRates& r = start.rates;
  const EulerAngles direct =
      wrapped({0.1 + r.alpha * seconds, 0.2 + r.beta * seconds, 0.3 + r.gamma * seconds});
  EXPECT_NEAR(model.angles().alpha, direct.alpha, 1e-7);
  EXPECT_NEAR(model.angles().beta, direct.beta, 1e-7);
  EXPECT_NEAR(model.angles().gamma, direct.gamma, 1e-7);
  ASSERT_EQ(model.grid().points.size(), pristine.points.size());
  EXPECT_EQ(std::memcmp(model.grid().points.data(), pristine.points.data(),
                        pristine.points.size() * sizeof(Vec3d)),
            0);
  EXPECT_EQ(std::memcmp(model.grid().normals.data(), pristine.normals.data(),
                        pristine.normals.size() * sizeof(Vec3d)),
            0);
}

// A change of shape lasts at most a second, and every frame of it, at every mode, has a picture.
TEST(Surfaces, AChangeOfShapeIsNeverABlankFrame) {
  for (const ModeSpec& mode : render_modes()) {
    DonutState start;
    start.mode = mode.mode;
    Model model(start, {80, 24, 2.0});
    for (std::size_t change = 0; change < 2 * surface_table().size(); ++change) {
      model.cycle_shape(change < surface_table().size() ? 1 : -1);
      ASSERT_TRUE(model.changing_shape());
      int frames = 0;
      for (; model.changing_shape(); ++frames) {
        FrameRenderer renderer;
        const Bounds box = covered_bounds(renderer.rasterize(model));
        const RasterGeometry g = model.viewport();
        ASSERT_GE(box.bottom, 0) << mode.name << " frame " << frames;
        // Something of a good size, not a dot.
        ASSERT_GE(std::max((box.bottom - box.top + 1.0) / g.height,
                           (box.right - box.left + 1.0) / g.width),
                  0.3)
            << mode.name << " frame " << frames;
        model.step();
      }
      EXPECT_LE(frames, model.fps());
      EXPECT_GE(frames, 2);
    }
  }
}

// Paused, a change of shape still runs to its end.
TEST(Surfaces, AChangeOfShapeRunsWhilePaused) {
  DonutState start;
  start.paused = true;
  Model model(start, {80, 24, 2.0});
  model.cycle_shape(1);
  for (int i = 0; i < 60 && model.changing_shape(); ++i) {
    model.advance(1.0 / 30.0);
  }
  EXPECT_FALSE(model.changing_shape());
  EXPECT_EQ(model.angles(), start.angles);
  EXPECT_EQ(model.surface().name, surface_table()[1].name);
}

TEST(Surfaces, TheMainParameterStepsWithinItsBounds) {
  DonutState start;
  start.shape = row("superquadric");
  Model model(start, {80, 24, 2.0});
  const SurfaceParameter& main = model.surface().parameters[0];
  const std::size_t before = model.grid().points.size();
  const SurfaceGrid first = model.grid();
  model.change_main_parameter(1);
  EXPECT_DOUBLE_EQ(model.surface_values()[0], main.default_value + main.step);
  EXPECT_NE(std::memcmp(model.grid().points.data(), first.points.data(),
                        std::min(before, model.grid().points.size()) * sizeof(Vec3d)),
            0);  // resampled
  for (int i = 0; i < 100; ++i) {
    model.change_main_parameter(-1);
  }
  EXPECT_DOUBLE_EQ(model.surface_values()[0], main.low);
  // The torus's main parameter is R.
  Model torus(DonutState{}, {80, 24, 2.0});
  torus.change_main_parameter(1);
  EXPECT_DOUBLE_EQ(torus.state().major_radius, kDefaultMajorRadius + 0.25);
}

// The torus's tube radius r: the fast path draws the torus of R / r, fitted, which is the same
// picture as R and r scaled to the screen.
TEST(Surfaces, TheTorussTubeRadiusDrawsTheTorusOfTheRatio) {
  DonutState thin;
  thin.shape_values[0][1] = 0.5;
  DonutState ratio;
  ratio.major_radius = 4.0;
  const Model a(thin, {80, 24, 2.0});
  const Model b(ratio, {80, 24, 2.0});
  EXPECT_EQ(a.cloud().major_radius(), 4.0);
  FrameRenderer ra, rb;
  const LuminanceRamp ramp("classic", {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"},
                           "t");
  EXPECT_EQ(ra.render(a, ramp).to_text(), rb.render(b, ramp).to_text());
}

// The grid path draws the torus too, and agrees with its ray cast: one renderer for any grid.
TEST(Surfaces, TheGridPathDrawsTheTorusAsTheRaysSeeIt) {
  const SurfaceSpec& torus = surface_table()[0];
  const SurfaceValues values = torus.default_values();
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    for (const EulerAngles& angles : test_orientations(4)) {
      const RasterGeometry geometry{80, 24, 2.0};
      const ScreenMapping mapping =
          fit_sphere_to_raster(torus.extent(values).bounding_radius, projection, geometry);
      const SampleCounts counts = automatic_grid_counts(torus.extent(values), mapping);
      SurfaceGrid grid;
      torus.build(values, counts.theta, counts.phi, grid);
      Raster raster(geometry);
      raster.clear();
      GridRasterizer().draw(grid, true, angles, {mapping}, raster);
      const Mat3 turn = rotation_zyx(angles);
      const auto result = compare_raster_with_rays(
          raster, mapping, [&](const Ray& ray) { return cast(ray, turn, values[0], mapping); },
          kLightFromViewer);
      EXPECT_EQ(result.holes, 0);
      EXPECT_LE(result.wrong_depth, 2 + result.compared / 100);
    }
  }
}

}  // namespace
}  // namespace donut
