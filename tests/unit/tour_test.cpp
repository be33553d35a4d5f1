// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/speed.hpp"
#include "donut/scene/tour.hpp"

namespace donut {
namespace {

const CellGrid kScreen{80, 24, 2.0};

TEST(Speed, TheDigitsAreAGeometricScaleWithFiveAsTheRatesSay) {
  EXPECT_EQ(speed_factor(5), 1.0);  // exactly: today's picture
  EXPECT_DOUBLE_EQ(speed_factor(1), 0.25);
  EXPECT_DOUBLE_EQ(speed_factor(3), 0.5);
  EXPECT_DOUBLE_EQ(speed_factor(7), 2.0);
  EXPECT_DOUBLE_EQ(speed_factor(9), 4.0);
  for (int speed = kMinSpeed; speed < kMaxSpeed; ++speed) {
    EXPECT_DOUBLE_EQ(speed_factor(speed + 1) / speed_factor(speed), std::sqrt(2.0));
  }
  EXPECT_EQ(speed_factor(0), speed_factor(1));
  EXPECT_EQ(speed_factor(12), speed_factor(9));
}

TEST(Speed, TheModelAdvancesBySpeedTimesTheRatesWhichStayAsSet) {
  DonutState start;
  start.rates = {0.5, -0.25, 1.0};
  Model model(start, kScreen);
  model.set_speed(9);
  model.advance(0.5);
  EXPECT_DOUBLE_EQ(model.angles().alpha, 4.0 * 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(model.angles().beta, wrapped(EulerAngles{0.0, 4.0 * -0.25 * 0.5, 0.0}).beta);
  EXPECT_DOUBLE_EQ(model.angles().gamma, 4.0 * 1.0 * 0.5);
  EXPECT_EQ(model.rates().alpha, 0.5);
  EXPECT_EQ(model.rates().gamma, 1.0);

  model.set_speed(1);
  const double before = model.angles().alpha;
  model.step();  // one frame of 1/30 s at a quarter of the rate
  EXPECT_DOUBLE_EQ(model.angles().alpha, before + 0.25 * 0.5 / kDefaultFps);
  EXPECT_EQ(model.speed(), 1);
  model.set_speed(42);
  EXPECT_EQ(model.speed(), kMaxSpeed);
}

TEST(Speed, AtTheDefaultTheAnglesAreBitForBitThoseOfTheRates) {
  Model model(DonutState{}, kScreen);
  model.advance(0.123);
  model.step();
  EXPECT_EQ(model.speed(), kDefaultSpeed);
  const EulerAngles expected =
      advanced(advanced(EulerAngles{}, kDefaultRates, 0.123), kDefaultRates, 1.0 / kDefaultFps);
  EXPECT_EQ(model.angles().alpha, expected.alpha);
  EXPECT_EQ(model.angles().beta, expected.beta);
  EXPECT_EQ(model.angles().gamma, expected.gamma);
}

TEST(Tour, EachStopHasItsPeriodAndTheFirstComesBackAfterTheLast) {
  // Three stops of 20 s: 0 until 20 s, then 1, then 2, then 0 again from 60 s.
  EXPECT_EQ(tour_moment(3, 20.0, 0.0).shown(), 0U);
  EXPECT_EQ(tour_moment(3, 20.0, 19.9).shown(), 0U);
  EXPECT_EQ(tour_moment(3, 20.0, 25.0).shown(), 1U);
  EXPECT_EQ(tour_moment(3, 20.0, 45.0).shown(), 2U);
  EXPECT_EQ(tour_moment(3, 20.0, 65.0).shown(), 0U);
  const TourMoment steady = tour_moment(3, 20.0, 30.0);
  EXPECT_EQ(steady.from, 1U);
  EXPECT_EQ(steady.to, 1U);
  EXPECT_EQ(steady.progress, 1.0);
}

TEST(Tour, TheTransitionTakesASecondAndSwitchesAtItsMidpoint) {
  const TourMoment start = tour_moment(3, 20.0, 40.0);
  EXPECT_EQ(start.from, 1U);
  EXPECT_EQ(start.to, 2U);
  EXPECT_EQ(start.progress, 0.0);
  EXPECT_EQ(start.shown(), 1U);
  const TourMoment early = tour_moment(3, 20.0, 40.25);
  EXPECT_DOUBLE_EQ(early.progress, 0.25);
  EXPECT_EQ(early.shown(), 1U);
  const TourMoment late = tour_moment(3, 20.0, 40.75);
  EXPECT_DOUBLE_EQ(late.progress, 0.75);
  EXPECT_EQ(late.shown(), 2U);
  EXPECT_EQ(tour_moment(3, 20.0, 41.0).progress, 1.0);
  // Back to the first: from the last.
  const TourMoment wrap = tour_moment(3, 20.0, 60.5);
  EXPECT_EQ(wrap.from, 2U);
  EXPECT_EQ(wrap.to, 0U);
  // A short period's transition is half of it at most; the very start is no transition.
  EXPECT_DOUBLE_EQ(tour_moment(3, 1.0, 1.25).progress, 0.5);
  EXPECT_EQ(tour_moment(3, 20.0, 0.5).progress, 1.0);
}

TEST(Tour, OneStopOrNoTimeStaysAtTheFirst) {
  EXPECT_EQ(tour_moment(1, 20.0, 100.5).shown(), 0U);
  EXPECT_EQ(tour_moment(1, 20.0, 100.5).progress, 1.0);
  EXPECT_EQ(tour_moment(4, 20.0, -3.0).shown(), 0U);
}

TEST(Tour, TheStopsStartAsAskedAndLeaveOutWhatTheTerminalCannotShow) {
  DonutState start;
  start.palette = find_palette("amber");
  const auto all = tour_stops(start, true, true);
  ASSERT_GE(all.size(), 4U);
  EXPECT_EQ(all[0].palette, start.palette);
  EXPECT_EQ(all[0].mode, start.mode);
  EXPECT_EQ(all[0].light, start.light);
  bool some_colour = false;
  const auto ascii = tour_stops(start, false, false);
  EXPECT_GE(ascii.size(), 2U);
  for (const TourStop& stop : ascii) {
    ASSERT_TRUE(stop.mode.has_value());
    EXPECT_FALSE(mode_spec(*stop.mode).needs_unicode) << stop.name;
  }
  for (std::size_t i = 1; i < all.size(); ++i) {
    some_colour = some_colour || (all[i].palette && *all[i].palette != kPaletteOff);
    EXPECT_LT(all[i].palette.value_or(0), colour_palettes().size()) << all[i].name;
    EXPECT_TRUE(all[i].light.has_value()) << all[i].name;
  }
  EXPECT_TRUE(some_colour);
  const auto plain = tour_stops(start, true, false);
  for (std::size_t i = 1; i < plain.size(); ++i) {
    EXPECT_FALSE(plain[i].palette.has_value()) << plain[i].name;
  }
}

TEST(Tour, AStopSetsItsModeColourAndLightAndKeepsTheRest) {
  DonutState start;
  start.major_radius = 3.0;
  Model model(start, kScreen);
  model.set_speed(7);
  for (const TourStop& stop : tour_stops(start, true, true)) {
    apply_tour_stop(model, stop, true);
    EXPECT_EQ(model.state().mode, stop.mode) << stop.name;
    EXPECT_EQ(model.state().palette, stop.palette.value_or(model.state().palette)) << stop.name;
    if (stop.light) {
      EXPECT_EQ(model.state().light, *stop.light) << stop.name;
    }
    EXPECT_EQ(model.state().major_radius, 3.0);
    EXPECT_EQ(model.speed(), 7);
  }
}

}  // namespace
}  // namespace donut
