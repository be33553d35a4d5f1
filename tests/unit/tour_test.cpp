// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/speed.hpp"
#include "donut/scene/tour.hpp"
#include "donut/surface/surface_table.hpp"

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
  EXPECT_EQ(all[0].dressed.palette, start.palette);
  EXPECT_EQ(all[0].dressed.mode, start.mode);
  EXPECT_EQ(all[0].dressed.light, start.light);
  bool some_colour = false;
  const auto ascii = tour_stops(start, false, false);
  EXPECT_GE(ascii.size(), 2U);
  for (const TourStop& stop : ascii) {
    EXPECT_FALSE(mode_spec(stop.dressed.mode).needs_unicode) << stop.name;
    EXPECT_EQ(stop.dressed.palette, start.palette) << "no colours here: " << stop.name;
  }
  for (std::size_t i = 1; i < all.size(); ++i) {
    some_colour = some_colour || all[i].dressed.palette != start.palette;
    EXPECT_LT(all[i].dressed.palette, colour_palettes().size()) << all[i].name;
    EXPECT_GE(all[i].dressed.light, 0) << all[i].name;
  }
  EXPECT_TRUE(some_colour);
}

TEST(Tour, AStopSetsItsModeColourAndLightAndKeepsTheRest) {
  DonutState start;
  start.major_radius = 3.0;
  Model model(start, kScreen);
  model.set_speed(7);
  for (const TourStop& stop : tour_stops(start, true, true)) {
    apply_tour_stop(model, stop);
    EXPECT_EQ(model.state().mode, stop.dressed.mode) << stop.name;
    EXPECT_EQ(model.state().palette, stop.dressed.palette) << stop.name;
    EXPECT_EQ(model.state().light, stop.dressed.light) << stop.name;
    EXPECT_EQ(model.state().major_radius, 3.0);
    EXPECT_EQ(model.speed(), 7);
    EXPECT_EQ(model.state().shape, 0U) << "a tour over the looks alone keeps the shape";
  }
}

// Looks worn over the start, as ui/looks.hpp makes them: a braille one and a text one.
std::vector<TourLook> two_looks(const DonutState& start) {
  std::vector<TourLook> looks{{"bright", start}, {"dim", start}};
  looks[0].dressed.mode = RenderMode::Braille;
  looks[0].dressed.specular = 0.6;
  looks[0].dressed.palette = find_palette("ice");
  looks[1].dressed.ambient = 0.3;
  return looks;
}

// The tour at explicit times: every stop moves on to the next shape with the shapes' own
// change (one shrinks as the next grows), and the looks are among the stops.
TEST(Tour, ItMovesThroughTheShapesAndTheLooks) {
  const DonutState start;
  const auto looks = two_looks(start);
  Model model(start, kScreen);
  const auto stops = tour_stops(start, true, true, {model.shape_count(), false, looks});
  ASSERT_GE(stops.size(), model.shape_count());
  EXPECT_EQ(stops.size() % model.shape_count(), 0U) << "whole rounds of the shapes";
  constexpr double kPeriod = 20.0;
  std::set<std::size_t> shapes;
  std::set<double> speculars;
  std::size_t shown = 0;
  for (double t = 0.0; t < kPeriod * static_cast<double>(stops.size()); t += 0.25) {
    const std::size_t now = tour_moment(stops.size(), kPeriod, t).shown();
    if (now != shown) {
      shown = now;
      const std::size_t before = model.state().shape;
      apply_tour_stop(model, stops[now]);
      EXPECT_NE(model.state().shape, before) << "at " << t << " s";
      EXPECT_TRUE(model.changing_shape()) << "at " << t << " s";
      EXPECT_EQ(model.layers().count, 2) << "both shapes drawn during the change";
    }
    model.advance(0.25);
    shapes.insert(model.state().shape);
    speculars.insert(model.state().specular);
  }
  EXPECT_EQ(shapes.size(), surface_table().size()) << "every shape of the table";
  EXPECT_TRUE(speculars.count(0.6)) << "the looks' stops were worn";
  // Long after the last stop began, its change of shape is over: one shape drawn.
  EXPECT_FALSE(model.changing_shape());
}

// --shape or --model pins the tour to the start's shape; the looks still change.
TEST(Tour, APinnedTourKeepsItsShapeAndChangesTheLooks) {
  DonutState start;
  start.shape = *find_surface("knot");
  const auto looks = two_looks(start);
  Model model(start, kScreen);
  const auto stops = tour_stops(start, true, true, {model.shape_count(), true, looks});
  std::set<RenderMode> modes;
  for (double t = 0.0; t < 20.0 * static_cast<double>(stops.size()); t += 5.0) {
    apply_tour_stop(model, stops[tour_moment(stops.size(), 20.0, t).shown()]);
    EXPECT_EQ(model.state().shape, start.shape) << "at " << t << " s";
    EXPECT_FALSE(model.changing_shape());
    modes.insert(model.state().mode);
  }
  EXPECT_GE(modes.size(), 3U);
}

}  // namespace
}  // namespace donut
