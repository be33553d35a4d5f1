// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "donut/scene/model.hpp"

namespace donut {

// The screensaver's tour: every `period` seconds it moves on to the next of a list of stops,
// with a transition of at most kTourTransitionSeconds.
inline constexpr int kDefaultTourSeconds = 20;
inline constexpr int kMinTourSeconds = 2;
inline constexpr int kMaxTourSeconds = 3600;
inline constexpr double kTourTransitionSeconds = 1.0;

// A look (ui/looks.hpp) for the tour: its name and the start state wearing it.
struct TourLook {
  std::string_view name;
  DonutState dressed;
};

// What a stop applies: the fields a look sets (Model::wear) as `dressed` has them, and the shape,
// where the tour moves through the shapes.
struct TourStop {
  std::string_view name;
  DonutState dressed;
  std::optional<std::size_t> shape;  // a row of the shape cycle (Model::cycle_shape)
};

// What the tour moves through besides the mode, colour and light combinations of its table.
struct TourRange {
  std::size_t shape_count = 1;  // the rows of the shape cycle (Model::shape_count())
  bool shape_pinned = false;    // --shape or --model: every stop keeps the start's shape
  std::span<const TourLook> looks;
};

// Where a tour is: in a transition from stop `from` to stop `to`, `progress` (0 to 1) of the
// way; between transitions from and to are the same stop and progress is 1.
struct TourMoment {
  std::size_t from = 0;
  std::size_t to = 0;
  double progress = 1.0;

  // What a setting that cannot morph shows: it switches at the transition's midpoint.
  std::size_t shown() const { return progress < 0.5 ? from : to; }
};

// Where a tour of `stop_count` stops (at least 1), `period` seconds each (more than 0), is
// `seconds` after it started: stop k from k * period on, the transition into it taking the
// first min(kTourTransitionSeconds, period / 2) seconds of that; after the last, the first.
TourMoment tour_moment(std::size_t stop_count, double period, double seconds);

// The stops of the screensaver's tour, in order: the start state as it was asked for, then the
// mode, colour and light combinations of the table and the looks of `range`, each that this
// terminal shows (`unicode`: the sub-cell modes; `colour`: the palettes, which are left as they
// started without). Unless pinned, each stop also moves on to the next shape of the cycle, over
// whole rounds of the shapes (the looks start again where they run out).
std::vector<TourStop> tour_stops(const DonutState& start, bool unicode, bool colour,
                                 const TourRange& range = {});

// Wears the stop's fields and steps to its shape, with the change of shape the keys make.
void apply_tour_stop(Model& model, const TourStop& stop);

}  // namespace donut
