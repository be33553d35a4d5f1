// SPDX-License-Identifier: MIT
#include "donut/scene/tour.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"

namespace donut {
namespace {

// The tour's combinations, after the start state: each a mode, a colour (left out where the
// terminal has none) and a light, by their tables' names, picked to differ from their
// neighbours in all three.
struct TourRow {
  std::string_view name;
  RenderMode mode;
  std::string_view palette;
  std::string_view light;
};
constexpr std::array<TourRow, 5> kTourRows = {{
    {"braille, ice, upper-left", RenderMode::Braille, "ice", "upper-left"},
    {"text, amber, above", RenderMode::Text, "amber", "above"},
    {"half, fire, right", RenderMode::Half, "fire", "right"},
    {"quadrant, green, front", RenderMode::Quadrant, "green", "front"},
    {"text, gray, behind", RenderMode::Text, "gray", "behind"},
}};

std::optional<int> light_named(std::string_view name) {
  const auto& presets = light_presets();
  const auto found =
      std::find_if(presets.begin(), presets.end(),
                   [name](const LightPreset& preset) { return preset.name == name; });
  if (found == presets.end()) {
    return std::nullopt;
  }
  return static_cast<int>(found - presets.begin());
}

}  // namespace

TourMoment tour_moment(std::size_t stop_count, double period, double seconds) {
  if (stop_count < 2 || !(period > 0.0) || !(seconds > 0.0)) {
    return {};
  }
  const double laps = std::floor(seconds / period);
  const double into = seconds - laps * period;
  const auto count = static_cast<double>(stop_count);
  const auto to = static_cast<std::size_t>(std::fmod(laps, count));
  const double transition = std::min(kTourTransitionSeconds, period / 2.0);
  if (laps < 1.0 || into >= transition) {
    return {to, to, 1.0};
  }
  const std::size_t from = (to + stop_count - 1) % stop_count;
  return {from, to, into / transition};
}

std::vector<TourStop> tour_stops(const DonutState& start, bool unicode, bool colour,
                                 const TourRange& range) {
  std::vector<TourStop> looks{{"as started", start, std::nullopt}};
  for (const TourRow& row : kTourRows) {
    if (mode_spec(row.mode).needs_unicode && !unicode) {
      continue;
    }
    TourStop stop{row.name, start, std::nullopt};
    stop.dressed.mode = row.mode;
    stop.dressed.palette = colour ? find_palette(row.palette) : start.palette;
    if (const std::optional<int> light = light_named(row.light)) {
      stop.dressed.light = *light;
      stop.dressed.toward_light = light_presets()[static_cast<std::size_t>(*light)].toward;
    }
    looks.push_back(stop);
  }
  for (const TourLook& look : range.looks) {
    if (!mode_spec(look.dressed.mode).needs_unicode || unicode) {
      looks.push_back({look.name, look.dressed, std::nullopt});
      looks.back().dressed.palette = colour ? look.dressed.palette : start.palette;
    }
  }
  if (range.shape_pinned || range.shape_count < 2) {
    return looks;
  }
  // Whole rounds of the shapes, so that the last stop's shape is the one before the first's.
  const std::size_t rounds = (looks.size() + range.shape_count - 1) / range.shape_count;
  std::vector<TourStop> stops;
  for (std::size_t k = 0; k < rounds * range.shape_count; ++k) {
    stops.push_back(looks[k % looks.size()]);
    stops.back().shape = (start.shape + k) % range.shape_count;
  }
  return stops;
}

void apply_tour_stop(Model& model, const TourStop& stop) {
  model.wear(stop.dressed);
  if (stop.shape && *stop.shape != model.state().shape && *stop.shape < model.shape_count()) {
    model.cycle_shape(static_cast<int>(*stop.shape) - static_cast<int>(model.state().shape));
  }
}

}  // namespace donut
