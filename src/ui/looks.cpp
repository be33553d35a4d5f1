// SPDX-License-Identifier: MIT
#include "donut/ui/looks.hpp"

#include <algorithm>
#include <array>

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"

namespace donut {
namespace {

// Chosen from screenshots of xterm with DejaVu Sans Mono (scripts/screenshots).
constexpr std::array<Look, 6> kLooks = {{
    {"classic", RenderMode::Text, "off", "front", std::nullopt, 0.0, "classic"},
    {"glacier", RenderMode::Quadrant, "ice", "above", 0.15, 0.6, "classic"},
    {"ember", RenderMode::Quadrant, "fire", "upper-left", std::nullopt, 0.2, "classic"},
    {"porcelain", RenderMode::Half, "gray", "upper-left", 0.1, 0.3, "classic"},
    {"amber-terminal", RenderMode::Text, "amber", "above", std::nullopt, 0.0, "fine"},
    {"phosphor", RenderMode::Text, "green", "upper-left", std::nullopt, 0.0, "fine"},
}};

std::size_t light_index(std::string_view name) {
  const auto& presets = light_presets();
  const auto preset = std::find_if(presets.begin(), presets.end(),
                                   [name](const LightPreset& p) { return p.name == name; });
  return static_cast<std::size_t>(preset - presets.begin());
}

}  // namespace

std::span<const Look> looks() {
  return kLooks;
}

std::size_t find_look(std::string_view name) {
  const auto look =
      std::find_if(kLooks.begin(), kLooks.end(), [name](const Look& l) { return l.name == name; });
  return static_cast<std::size_t>(look - kLooks.begin());
}

std::string look_names() {
  std::string names;
  for (const Look& look : kLooks) {
    names += (names.empty() ? "" : ", ") + std::string(look.name);
  }
  return names;
}

std::size_t next_look(std::optional<std::size_t> worn, int steps, bool unicode) {
  const auto count = static_cast<long>(kLooks.size());
  long at = worn ? static_cast<long>(*worn) : (steps > 0 ? -1 : count);
  for (long tried = 0; tried < count; ++tried) {
    at = ((at + steps) % count + count) % count;
    if (unicode || !mode_spec(kLooks[static_cast<std::size_t>(at)].mode).needs_unicode) {
      break;
    }
  }
  return static_cast<std::size_t>(at);
}

void wear_look(const Look& look, const RampLibrary& ramps, DonutState& state) {
  const std::size_t light = light_index(look.light);
  state.mode = look.mode;
  state.palette = find_palette(look.palette);
  state.light = static_cast<int>(light);
  state.toward_light = light_presets()[light].toward;
  state.ambient = look.ambient;
  state.specular = look.specular;
  if (const std::size_t ramp = ramps.find(look.ramp); ramp < ramps.size()) {
    state.ramp = ramp;
  }
}

bool wears_look(const Look& look, const RampLibrary& ramps, const DonutState& state) {
  const std::size_t ramp = ramps.find(look.ramp);
  return state.mode == look.mode && state.palette == find_palette(look.palette) &&
         state.light == static_cast<int>(light_index(look.light)) &&
         state.ambient == look.ambient && state.specular == look.specular &&
         (ramp == ramps.size() || state.ramp == ramp);
}

std::vector<TourLook> tour_looks(const DonutState& start, const RampLibrary& ramps) {
  std::vector<TourLook> worn;
  for (const Look& look : kLooks) {
    worn.push_back({look.name, start});
    wear_look(look, ramps, worn.back().dressed);
  }
  return worn;
}

}  // namespace donut
