// SPDX-License-Identifier: MIT
#include "donut/scene/render_mode.hpp"

#include <algorithm>

#include "donut/scene/sampling.hpp"

namespace donut {

const std::array<ModeSpec, 5>& render_modes() {
  static constexpr std::array<ModeSpec, 5> kModes = {{
      {RenderMode::Text, "text", 1, 1, false, kMaxSamples},
      {RenderMode::Half, "half", 1, 2, true, kMaxSamples},
      {RenderMode::Quadrant, "quadrant", 2, 2, true, 3 * kMaxSamples},
      {RenderMode::Sextant, "sextant", 2, 3, true, 3 * kMaxSamples},
      {RenderMode::Braille, "braille", 2, 4, true, 3 * kMaxSamples},
  }};
  return kModes;
}

const ModeSpec& mode_spec(RenderMode mode) {
  return render_modes()[static_cast<std::size_t>(mode)];
}

std::optional<RenderMode> find_mode(std::string_view name) {
  for (const ModeSpec& spec : render_modes()) {
    if (spec.name == name) {
      return spec.mode;
    }
  }
  return std::nullopt;
}

RenderMode next_mode(RenderMode mode, int steps, bool unicode) {
  const auto count = static_cast<int>(render_modes().size());
  int index = static_cast<int>(mode);
  for (int tried = 0; tried < count; ++tried) {
    index = ((index + steps) % count + count) % count;
    if (unicode || !render_modes()[static_cast<std::size_t>(index)].needs_unicode) {
      return static_cast<RenderMode>(index);
    }
  }
  return RenderMode::Text;
}

RasterGeometry pixel_grid(CellGrid cells, RenderMode mode) {
  const ModeSpec& spec = mode_spec(mode);
  return {std::max(0, cells.columns) * spec.pixels_wide, std::max(0, cells.rows) * spec.pixels_tall,
          cells.cell_aspect * spec.pixels_wide / spec.pixels_tall,
          static_cast<double>(spec.pixels_wide), static_cast<double>(spec.pixels_tall)};
}

}  // namespace donut
