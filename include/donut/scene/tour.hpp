// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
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

// What a stop applies; what it leaves empty stays as it was. A new kind of stop (a shape, a
// look) is one more member here and one more line in apply_tour_stop().
struct TourStop {
  std::string_view name;
  std::optional<RenderMode> mode;
  std::optional<std::size_t> palette;  // index into colour_palettes()
  std::optional<int> light;            // index into light_presets()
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

// The stops of the screensaver's tour, in order: the mode, colour and light combinations of the
// table that this terminal shows (`unicode`: the sub-cell modes; `colour`: the palettes). The
// first is the start state as it was asked for.
std::vector<TourStop> tour_stops(const DonutState& start, bool unicode, bool colour);

// Sets what `stop` names through the model's setters (a mode this terminal cannot show is
// left out of tour_stops() beforehand).
void apply_tour_stop(Model& model, const TourStop& stop, bool unicode);

}  // namespace donut
