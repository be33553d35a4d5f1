// SPDX-License-Identifier: MIT
#include "donut/frame/mode_drawing.hpp"

#include <array>
#include <cstddef>
#include <type_traits>

namespace donut {

namespace {

constexpr std::array<ModeDrawing, 5> kDrawings = {{
    {RenderMode::Text, compose_text, "the ramp", false},
    {RenderMode::Half, compose_half, "half blocks", true},
    {RenderMode::Quadrant, compose_quadrant, "quadrant blocks", true},
    {RenderMode::Sextant, compose_sextant, "sextant blocks", true},
    {RenderMode::Braille, compose_braille, "braille dots", true},
}};

// Indexed by mode, as render_modes() is: a row out of place, or one missing, does not build.
constexpr bool in_mode_order() {
  for (std::size_t i = 0; i < kDrawings.size(); ++i) {
    if (kDrawings[i].mode != static_cast<RenderMode>(i)) {
      return false;
    }
  }
  return kDrawings.size() == std::tuple_size_v<std::decay_t<decltype(render_modes())>>;
}
static_assert(in_mode_order(), "one ModeDrawing per RenderMode, in render_modes()' order");

}  // namespace

const ModeDrawing& mode_drawing(RenderMode mode) {
  return kDrawings[static_cast<std::size_t>(mode)];
}

}  // namespace donut
