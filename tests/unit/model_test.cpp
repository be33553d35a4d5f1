// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "donut/colour/palette.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/input/keys.hpp"
#include "donut/math/rotation.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/sampling.hpp"
#include "mat3_checks.hpp"

namespace donut {
namespace {

const CellGrid kScreen{80, 24, 2.0};

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool same_bits(const PristineCloud& a, const PristineCloud& b) {
  return a.counts() == b.counts() && a.major_radius() == b.major_radius() &&
         std::memcmp(a.rings().data(), b.rings().data(),
                     a.rings().size() * sizeof(PristineCloud::Ring)) == 0 &&
         same_bits(a.sin_phi(), b.sin_phi()) && same_bits(a.cos_phi(), b.cos_phi());
}

TEST(Model, AMillionAdvancesMatchTheDirectAngleAndLeaveTheCloudUntouched) {
  DonutState start;
  start.rates = {1.2, 0.35, 0.6};
  start.angles = {0.1, 0.2, 0.3};
  Model model(start, kScreen);
  const PristineCloud pristine = model.cloud();
  constexpr int kSteps = 1'000'000;
  const double dt = 1.0 / 30.0;
  for (int i = 0; i < kSteps; ++i) {
    model.advance(dt);
  }
  const double seconds = kSteps * dt;
  const EulerAngles direct =
      wrapped({0.1 + 1.2 * seconds, 0.2 + 0.35 * seconds, 0.3 + 0.6 * seconds});
  EXPECT_NEAR(model.angles().alpha, direct.alpha, 1e-7);
  EXPECT_NEAR(model.angles().beta, direct.beta, 1e-7);
  EXPECT_NEAR(model.angles().gamma, direct.gamma, 1e-7);
  EXPECT_TRUE(same_bits(model.cloud(), pristine));

  DonutState at_direct = start;
  at_direct.angles = direct;
  const Model fresh(at_direct, kScreen);
  const LuminanceRamp ramp("classic", {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"},
                           "t");
  FrameRenderer a, b;
  EXPECT_EQ(a.render(model, ramp).to_text(), b.render(fresh, ramp).to_text());
}

TEST(Model, AnglesStayWrapped) {
  DonutState start;
  start.rates = {-kMaxRate, kMaxRate, 3.0};
  Model model(start, kScreen);
  for (int i = 0; i < 10000; ++i) {
    model.advance(0.37);
    for (double angle : {model.angles().alpha, model.angles().beta, model.angles().gamma}) {
      ASSERT_GE(angle, 0.0);
      ASSERT_LT(angle, kTwoPi);
    }
  }
}

// 0 stops every rate; a speed digit after it brings them back as they were (5 is "as set"),
// and one after the rates were set again leaves those.
TEST(Model, ASpeedAfterAStopBringsTheRatesBack) {
  Model model(DonutState{}, {80, 24, 2.0});
  const AngularRates before = model.rates();
  model.stop_rotation();
  EXPECT_EQ(model.rates(), AngularRates{});
  model.set_speed(5);
  EXPECT_EQ(model.rates(), before);
  model.stop_rotation();
  model.set_rates({0.5, 0.0, 0.0});
  model.set_speed(7);
  EXPECT_EQ(model.rates(), (AngularRates{0.5, 0.0, 0.0}));
  model.set_rates({});
  model.set_speed(5);
  EXPECT_EQ(model.rates(), AngularRates{});
}

TEST(Model, PausedAdvanceDoesNothingButStepMovesOneFrame) {
  DonutState start;
  start.paused = true;
  start.rates = {0.9, 0.0, -0.3};
  Model model(start, kScreen, 30);
  model.advance(5.0);
  EXPECT_EQ(model.angles(), EulerAngles{});
  model.step();
  EXPECT_NEAR(model.angles().alpha, 0.9 / 30, 1e-15);
  EXPECT_NEAR(model.angles().gamma, wrap_angle(-0.3 / 30), 1e-15);
  model.toggle_pause();
  model.advance(0.5);
  EXPECT_NEAR(model.angles().alpha, 0.9 / 30 + 0.45, 1e-12);
}

TEST(Model, ResetReturnsToTheStart) {
  DonutState start;
  start.angles = {1.0, 2.0, 3.0};
  start.major_radius = 3.0;
  Model model(start, kScreen);
  const SampleCounts counts = model.cloud().counts();
  model.advance(1.7);
  model.change_rate(Axis::Beta, 0.4);
  model.change_major_radius(1.0);
  model.scale_density(2.0);
  model.toggle_projection();
  model.toggle_pause();
  model.cycle_ramp(1, 3);
  model.cycle_light(1);
  model.cycle_palette(1);
  model.nudge({0.3, 0.0, 0.0});
  model.reset();
  EXPECT_EQ(model.state().angles, start.angles);
  EXPECT_EQ(model.state().rates, start.rates);
  EXPECT_EQ(model.state().major_radius, 3.0);
  EXPECT_EQ(model.state().density, 1.0);
  EXPECT_EQ(model.state().projection, Projection::Perspective);
  EXPECT_TRUE(model.paused());  // pausing is the user's, not part of the picture
  EXPECT_EQ(model.state().ramp, 0U);
  EXPECT_EQ(model.state().light, start.light);
  EXPECT_EQ(model.state().toward_light, start.toward_light);
  EXPECT_EQ(model.state().palette, start.palette);
  EXPECT_EQ(model.cloud().counts(), counts);
  EXPECT_EQ(model.cloud().major_radius(), 3.0);
}

TEST(Model, ChangingRadiusOrDensityRebuildsTheCloudAndKeepsTheAngles) {
  DonutState start;
  start.angles = {0.5, 0.25, 0.125};
  Model model(start, kScreen);
  const SampleCounts before = model.cloud().counts();
  model.change_major_radius(0.5);
  EXPECT_EQ(model.cloud().major_radius(), 2.5);
  EXPECT_EQ(model.angles(), start.angles);
  model.scale_density(2.0);
  EXPECT_GT(model.cloud().counts().theta, before.theta);
  EXPECT_GT(model.cloud().counts().phi, before.phi);
  EXPECT_EQ(model.angles(), start.angles);
}

TEST(Model, LimitsHold) {
  Model model(DonutState{}, kScreen);
  for (int i = 0; i < 200; ++i) {
    model.change_major_radius(1.0);
    model.change_rate(Axis::Alpha, 1.0);
    model.scale_density(2.0);
  }
  EXPECT_EQ(model.state().major_radius, kMaxMajorRadius);
  EXPECT_EQ(model.rates().alpha, kMaxRate);
  EXPECT_EQ(model.state().density, kMaxDensity);
  EXPECT_LE(model.cloud().counts().total(), kMaxSamples);
  for (int i = 0; i < 400; ++i) {
    model.change_major_radius(-1.0);
    model.change_rate(Axis::Alpha, -1.0);
    model.scale_density(0.5);
  }
  EXPECT_EQ(model.state().major_radius, kMinMajorRadius);
  EXPECT_EQ(model.rates().alpha, -kMaxRate);
  EXPECT_EQ(model.state().density, kMinDensity);
  EXPECT_GE(model.cloud().counts().theta, 4);
}

TEST(Model, RateStepsLandOnMultiplesOfTheStepAndReachZero) {
  Model model(DonutState{}, kScreen);  // beta starts at 0.35, between two steps
  model.change_rate(Axis::Beta, -kRateStep);
  EXPECT_NEAR(model.rates().beta, 0.2, 1e-12);
  model.change_rate(Axis::Beta, -kRateStep);
  EXPECT_EQ(model.rates().beta, 0.0) << "exactly 0, not 0.35 - 2 * 0.2";
  model.change_rate(Axis::Beta, -kRateStep);
  EXPECT_NEAR(model.rates().beta, -0.2, 1e-12);
  DonutState odd;
  odd.rates = {0.35, -0.05, 9.9};
  Model up(odd, kScreen);
  up.change_rate(Axis::Alpha, kRateStep);
  up.change_rate(Axis::Beta, kRateStep);
  up.change_rate(Axis::Gamma, kRateStep);
  EXPECT_NEAR(up.rates().alpha, 0.4, 1e-12);
  EXPECT_EQ(up.rates().beta, 0.0);
  EXPECT_EQ(up.rates().gamma, kMaxRate);
  // From anywhere, pressing one way comes to exactly 0 and on to exactly the limit, a whole
  // step at a time once on the grid.
  for (double from : {1.2, 0.35, 0.6, -3.33, 9.99, -10.0}) {
    DonutState state;
    state.rates.alpha = from;
    Model stepped(state, kScreen);
    const double direction = from > 0 ? -1.0 : 1.0;
    bool passed_zero = false;
    for (int press = 0; press < 120; ++press) {
      const double before = stepped.rates().alpha;
      stepped.change_rate(Axis::Alpha, direction * kRateStep);
      const double moved = std::abs(stepped.rates().alpha - before);
      if (std::abs(before) < kMaxRate) {
        EXPECT_GT(moved, 0.0) << from;
        EXPECT_LE(moved, kRateStep + 1e-12) << from;
      }
      passed_zero = passed_zero || stepped.rates().alpha == 0.0;
      const double steps = stepped.rates().alpha / kRateStep;
      EXPECT_NEAR(steps, std::round(steps), 1e-9) << from << " -> " << stepped.rates().alpha;
    }
    EXPECT_TRUE(passed_zero) << "from " << from << " the rate never read exactly 0";
    EXPECT_EQ(stepped.rates().alpha, direction * kMaxRate) << from;
  }
}

TEST(Model, FixedSamplesAreExactAndScaleWithDensity) {
  DonutState start;
  start.samples = SampleCounts{90, 315};
  Model model(start, kScreen);
  EXPECT_EQ(model.cloud().counts(), (SampleCounts{90, 315}));
  model.set_screen({200, 60, 2.0});
  EXPECT_EQ(model.cloud().counts(), (SampleCounts{90, 315}));
  model.scale_density(2.0);
  EXPECT_EQ(model.cloud().counts(), (SampleCounts{180, 630}));
}

TEST(Model, AutomaticSamplesFollowTheViewport) {
  Model model(DonutState{}, kScreen);
  const SampleCounts small = model.cloud().counts();
  model.set_screen({400, 150, 2.0});
  const SampleCounts large = model.cloud().counts();
  EXPECT_GT(large.theta, small.theta);
  EXPECT_GT(large.phi, small.phi);
  EXPECT_EQ(model.mapping().center_x, 200.0);
}

TEST(Model, AStartPaletteOutOfRangeIsOff) {
  DonutState start;
  start.palette = colour_palettes().size();
  Model model(start, kScreen);
  EXPECT_EQ(model.state().palette, kPaletteOff);
  model.reset();
  EXPECT_EQ(model.state().palette, kPaletteOff);
}

TEST(Model, LightsAndPalettesGoRoundAndComeBack) {
  Model model(DonutState{}, kScreen);
  for (std::size_t i = 0; i < light_presets().size(); ++i) {
    model.cycle_light(1);
    EXPECT_EQ(model.state().toward_light,
              light_presets()[static_cast<std::size_t>(model.state().light)].toward);
  }
  EXPECT_EQ(model.state().light, 0);
  std::set<std::size_t> palettes;
  for (std::size_t i = 0; i < colour_palettes().size(); ++i) {
    model.cycle_palette(1);
    palettes.insert(model.state().palette);
  }
  EXPECT_EQ(model.state().palette, kPaletteOff);
  EXPECT_EQ(palettes.size(), colour_palettes().size()) << "every palette on the way";
}

TEST(Model, RampCyclesBothWays) {
  Model model(DonutState{}, kScreen);
  model.cycle_ramp(-1, 5);
  EXPECT_EQ(model.state().ramp, 4U);
  model.cycle_ramp(1, 5);
  model.cycle_ramp(1, 5);
  EXPECT_EQ(model.state().ramp, 1U);
  model.cycle_ramp(1, 0);
  EXPECT_EQ(model.state().ramp, 1U);
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

TEST(Model, TheDensityShownIsTheDensityDrawn) {
  // A big terminal at the highest density would pass the sample limit: the density stops where
  // the limit is, so the status line tells the truth.
  Model model(DonutState{}, {400, 150, 2.0});
  const SampleCounts base = model.cloud().counts();
  for (int i = 0; i < 20; ++i) {
    model.scale_density(1.25);
  }
  const double density = model.density();
  EXPECT_LT(density, kMaxDensity);
  EXPECT_EQ(model.state().density, density) << "a press past the limit asks for no more";
  EXPECT_LE(model.cloud().counts().total(), kMaxSamples);
  EXPECT_NEAR(model.cloud().counts().theta, base.theta * density, 2.0);  // rounding
  EXPECT_NEAR(model.cloud().counts().phi, base.phi * density, 2.0);

  DonutState dense;
  dense.density = kMaxDensity;
  const Model from_the_start(dense, {400, 150, 2.0});
  EXPECT_EQ(from_the_start.density(), density);
}

TEST(Model, DensityStepsComeBackToOne) {
  Model model(DonutState{}, {160, 30, 2.0});
  for (int i = 0; i < 30; ++i) {
    model.scale_density(1.25);  // up to the sample limit, off the 1.25 grid
  }
  ASSERT_GT(model.density(), 2.0);
  int presses = 0;
  while (model.density() > 1.0 && presses < 30) {
    model.scale_density(0.8);
    ++presses;
  }
  EXPECT_EQ(model.density(), 1.0);
  model.scale_density(0.8);
  EXPECT_EQ(model.density(), 0.8);
  model.scale_density(1.25);
  EXPECT_EQ(model.density(), 1.0);
}

TEST(Model, TheDensityAskedForSurvivesAHugeTerminal) {
  DonutState dense;
  dense.density = 4.0;
  Model model(dense, {80, 24, 2.0});
  const SampleCounts counts = model.cloud().counts();
  model.set_screen({400, 150, 2.0});
  EXPECT_LT(model.density(), 4.0) << "the sample limit stops it here";
  EXPECT_LE(model.cloud().counts().total(), kMaxSamples);
  model.set_screen({80, 24, 2.0});
  EXPECT_EQ(model.density(), 4.0);
  EXPECT_EQ(model.cloud().counts(), counts);
  // Up at the limit changes nothing, and forgets nothing.
  model.set_screen({400, 150, 2.0});
  const double limited = model.density();
  model.scale_density(1.25);
  EXPECT_EQ(model.density(), limited);
  model.set_screen({80, 24, 2.0});
  EXPECT_EQ(model.density(), 4.0);
  // A press acts on what is drawn: down from the limit, not from an unseen 4.
  model.set_screen({400, 150, 2.0});
  model.scale_density(0.8);
  EXPECT_NEAR(model.density(), limited * 0.8, 1e-12);
}

// The point of the torus nearest the viewer (smallest z once turned by `angles`), in the
// donut's own frame.
Vec3d nearest_point(const EulerAngles& angles, double major_radius) {
  const Mat3 t = rotation_zyx(angles);
  Vec3d best{};
  double nearest = 1e300;
  for (int i = 0; i < 360; ++i) {
    for (int j = 0; j < 360; ++j) {
      const Vec3d point = torus_point(major_radius, kTwoPi * i / 360, kTwoPi * j / 360);
      if (const double z = (t * point).z; z < nearest) {
        nearest = z;
        best = point;
      }
    }
  }
  return best;
}

// The angle of the turn that takes T(a) to T(b).
double turn_between(const EulerAngles& a, const EulerAngles& b) {
  const Mat3 turn = rotation_zyx(b) * transposed(rotation_zyx(a));
  const double trace = turn.m[0][0] + turn.m[1][1] + turn.m[2][2];
  return std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0));
}

TEST(Model, ADragTurnsTheNearSideTheWayOfTheDrag) {
  for (const EulerAngles& start : {EulerAngles{0.0, 0.0, 0.0}, EulerAngles{0.9, 0.3, 0.4},
                                   EulerAngles{2.0, 1.5, 5.0}, EulerAngles{4.0, kTwoPi / 4, 1.0}}) {
    DonutState state;
    state.angles = start;
    const Vec3d near = nearest_point(start, state.major_radius);
    const Vec3d seen = rotation_zyx(start) * near;
    // Right, then down (world y grows up); a few cells, as one step of a drag.
    Model right(state, kScreen);
    right.turn_by_drag(3, 0);
    const Vec3d moved_right = rotation_zyx(right.angles()) * near;
    EXPECT_GT(moved_right.x - seen.x, 0.05) << start.alpha << " " << start.beta;
    EXPECT_LT(std::abs(moved_right.y - seen.y), 0.01);
    Model down(state, kScreen);
    down.turn_by_drag(0, 2);
    const Vec3d moved_down = rotation_zyx(down.angles()) * near;
    EXPECT_LT(moved_down.y - seen.y, -0.05);
    EXPECT_LT(std::abs(moved_down.x - seen.x), 0.01);
    // Up and left are the other way.
    Model up_left(state, kScreen);
    up_left.turn_by_drag(-2, -2);
    const Vec3d moved_up_left = rotation_zyx(up_left.angles()) * near;
    EXPECT_LT(moved_up_left.x - seen.x, -0.05);
    EXPECT_GT(moved_up_left.y - seen.y, 0.05);
  }
}

TEST(Model, ADragTurnsByItsLengthOverTheBoundingRadiusAndBackAgain) {
  DonutState state;
  state.angles = {0.9, 0.3, 0.4};
  Model model(state, kScreen);
  const PristineCloud pristine = model.cloud();
  // A column is scale_x pixels a world unit; the bounding radius is R + 1 = 3.
  const double column = 1.0 / model.mapping().scale_x;
  model.turn_by_drag(4, 0);
  EXPECT_NEAR(turn_between(state.angles, model.angles()), 4 * column / 3.0, 1e-9);
  Model longer(state, kScreen);
  longer.turn_by_drag(8, 0);
  EXPECT_NEAR(turn_between(state.angles, longer.angles()),
              2 * turn_between(state.angles, model.angles()), 1e-9);
  // A row is cell_aspect columns tall: 1 row down turns as far as 2 columns across.
  Model row(state, kScreen);
  row.turn_by_drag(0, 1);
  EXPECT_NEAR(turn_between(state.angles, row.angles()), 2 * column / 3.0, 1e-9);
  // There and back, in steps as a drag comes: back where it started; the cloud untouched.
  for (const auto& [columns, rows] : {std::pair{3, 1}, std::pair{5, -2}, std::pair{-1, 4}}) {
    model.turn_by_drag(columns, rows);
  }
  for (const auto& [columns, rows] : {std::pair{1, -4}, std::pair{-5, 2}, std::pair{-3, -1}}) {
    model.turn_by_drag(columns, rows);
  }
  model.turn_by_drag(-4, 0);
  EXPECT_LT(turn_between(state.angles, model.angles()), 1e-9);
  EXPECT_NEAR(model.angles().alpha, state.angles.alpha, 1e-9);
  EXPECT_NEAR(model.angles().beta, state.angles.beta, 1e-9);
  EXPECT_NEAR(model.angles().gamma, state.angles.gamma, 1e-9);
  EXPECT_TRUE(same_bits(model.cloud(), pristine));
  EXPECT_EQ(model.rates(), state.rates) << "a drag leaves the rates alone";
  const EulerAngles back = model.angles();
  model.turn_by_drag(0, 0);
  EXPECT_EQ(model.angles(), back);
}

TEST(Model, ADragInEveryModeTurnsByTheSameScreenDistance) {
  // The same cells dragged turn the same, whatever the pixels a cell holds.
  DonutState state;
  state.angles = {0.5, 0.5, 0.5};
  Model text(state, kScreen);
  text.turn_by_drag(5, 2);
  state.mode = RenderMode::Braille;
  Model braille(state, kScreen);
  braille.turn_by_drag(5, 2);
  EXPECT_NEAR(turn_between(text.angles(), braille.angles()), 0.0, 0.02);
}

TEST(Wander, RatesStayWithinTheDriftAndTheLimits) {
  for (const AngularRates& around : {kDefaultRates, AngularRates{}, AngularRates{9.7, -9.9, 0.0}}) {
    for (double t = 0.0; t <= 3600.0; t += 0.25) {
      const AngularRates rates = wandering_rates(around, t);
      for (const auto& [rate, base] :
           {std::pair{rates.alpha, around.alpha}, std::pair{rates.beta, around.beta},
            std::pair{rates.gamma, around.gamma}}) {
        ASSERT_LE(std::abs(rate - base), kWanderDrift + 1e-12) << t;
        ASSERT_LE(std::abs(rate), kMaxRate) << t;
      }
    }
  }
}

TEST(Wander, RatesChangeSmoothlyOverMinutesAndAlikeEachRun) {
  const AngularRates start = wandering_rates(kDefaultRates, 0.0);
  std::array<double, 3> lowest{1e9, 1e9, 1e9};
  std::array<double, 3> highest{-1e9, -1e9, -1e9};
  AngularRates previous = start;
  for (double t = 0.0; t <= 600.0; t += 0.5) {
    const AngularRates rates = wandering_rates(kDefaultRates, t);
    const std::array<double, 3> now{rates.alpha, rates.beta, rates.gamma};
    const std::array<double, 3> before{previous.alpha, previous.beta, previous.gamma};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      lowest[axis] = std::min(lowest[axis], now[axis]);
      highest[axis] = std::max(highest[axis], now[axis]);
      // Slowly: under 0.07 rad/s a second (half a second apart here).
      EXPECT_LT(std::abs(now[axis] - before[axis]), 0.035) << "axis " << axis << " at " << t;
    }
    previous = rates;
  }
  for (std::size_t axis = 0; axis < 3; ++axis) {
    EXPECT_GT(highest[axis] - lowest[axis], 1.0) << "axis " << axis << " over ten minutes";
  }
  // Within a few seconds it barely moves; a minute later it is elsewhere.
  const AngularRates soon = wandering_rates(kDefaultRates, 2.0);
  const AngularRates later = wandering_rates(kDefaultRates, 60.0);
  const auto apart = [](const AngularRates& a, const AngularRates& b) {
    return std::abs(a.alpha - b.alpha) + std::abs(a.beta - b.beta) + std::abs(a.gamma - b.gamma);
  };
  EXPECT_LT(apart(start, soon), 0.3);
  EXPECT_GT(apart(start, later), 0.5);
  EXPECT_EQ(wandering_rates(kDefaultRates, 123.25), wandering_rates(kDefaultRates, 123.25));
  EXPECT_EQ(start, kDefaultRates) << "it starts at the start rates";
}

TEST(Model, SetRatesKeepsThemWithinTheLimits) {
  Model model(DonutState{}, kScreen);
  model.set_rates({20.0, -0.5, -30.0});
  EXPECT_EQ(model.rates(), (AngularRates{kMaxRate, -0.5, -kMaxRate}));
}

}  // namespace
}  // namespace donut
