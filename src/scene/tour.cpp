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

std::vector<TourStop> tour_stops(const DonutState& start, bool unicode, bool colour) {
  std::vector<TourStop> stops;
  stops.push_back({"as started", start.mode, start.palette,
                   start.light >= 0 ? std::optional<int>(start.light) : std::nullopt});
  for (const TourRow& row : kTourRows) {
    if (mode_spec(row.mode).needs_unicode && !unicode) {
      continue;
    }
    TourStop stop{row.name, row.mode, std::nullopt, light_named(row.light)};
    if (colour) {
      stop.palette = find_palette(row.palette);
    }
    stops.push_back(stop);
  }
  return stops;
}

void apply_tour_stop(Model& model, const TourStop& stop, bool unicode) {
  if (stop.palette && *stop.palette < colour_palettes().size()) {
    const auto now = static_cast<long long>(model.state().palette);
    model.cycle_palette(static_cast<int>(static_cast<long long>(*stop.palette) - now));
  }
  // The light and the mode step along their cycles to the stop's (a few steps at most).
  for (std::size_t tries = 0;
       stop.light && model.state().light != *stop.light && tries <= light_presets().size();
       ++tries) {
    model.cycle_light(1);
  }
  for (std::size_t tries = 0;
       stop.mode && model.state().mode != *stop.mode && tries <= render_modes().size(); ++tries) {
    model.cycle_mode(1, unicode);
  }
}

}  // namespace donut
