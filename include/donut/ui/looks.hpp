// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "donut/ramps/ramp.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/scene/tour.hpp"

namespace donut {

// A look: a named bundle of the settings that decide how the picture reads, chosen by looking at
// screenshots (scripts/screenshots). A look sets exactly these fields of the state and nothing
// else (not the rates, R, the density or the projection).
struct Look {
  std::string_view name;
  RenderMode mode;
  std::string_view palette;       // a name in colour_palettes()
  std::string_view light;         // a name in light_presets()
  std::optional<double> ambient;  // empty: the light preset's own
  double specular;                // 0 to 1
  std::string_view ramp;          // a name in the ramp library (text mode's glyphs)
  // Shadows (on, off) join these fields when the picture has them.
};

// The looks, in the order the look key steps through them; `classic` first: the seed's picture
// (text, front light, no colour).
std::span<const Look> looks();
// The look called `name`, or looks().size() when there is none.
std::size_t find_look(std::string_view name);
// "classic, glacier, ...": for --help and the error about a name that is none of them.
std::string look_names();

// The look the look key wears after `worn` (none: before the first), `steps` (+1 or -1) along
// the table and round, skipping those whose mode needs Unicode when `unicode` is false.
std::size_t next_look(std::optional<std::size_t> worn, int steps, bool unicode);

// Sets the look's fields of `state`: the mode, the palette, the light preset (its direction too),
// the ambient, the specular and the ramp (left as it is where `ramps` has no ramp of that name).
void wear_look(const Look& look, const RampLibrary& ramps, DonutState& state);
// Whether every field the look sets is as the look sets it: the status line names the look
// while this holds.
bool wears_look(const Look& look, const RampLibrary& ramps, const DonutState& state);
// Every look worn over `start`, for the tour's stops (scene/tour.hpp).
std::vector<TourLook> tour_looks(const DonutState& start, const RampLibrary& ramps);

}  // namespace donut
