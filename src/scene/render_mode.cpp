// SPDX-License-Identifier: MIT
#include "donut/scene/render_mode.hpp"

#include <algorithm>

#include "donut/scene/sampling.hpp"

namespace donut {

namespace {

constexpr unsigned kBlocks = kGlyphsUnicode;
constexpr std::array<ModeSpec, 5> kModes = {{
    {RenderMode::Text, "text", 1, 1, false, 0, RenderMode::Text, kMaxSamples},
    {RenderMode::Half, "half", 1, 2, true, kBlocks, RenderMode::Text, kMaxSamples},
    {RenderMode::Quadrant, "quadrant", 2, 2, true, kBlocks, RenderMode::Half, 3 * kMaxSamples},
    {RenderMode::Sextant, "sextant", 2, 3, true, kBlocks | kGlyphsSextants, RenderMode::Quadrant,
     3 * kMaxSamples},
    {RenderMode::Braille, "braille", 2, 4, true, kGlyphsUnicode | kGlyphsBraille,
     RenderMode::Sextant, 3 * kMaxSamples},
}};

// Every row in its mode's place, saying alike whether it needs Unicode, and every fallback chain
// ending at a mode that needs no glyph set.
constexpr bool well_formed() {
  for (std::size_t i = 0; i < kModes.size(); ++i) {
    const ModeSpec& spec = kModes[i];
    if (spec.mode != static_cast<RenderMode>(i) ||
        spec.needs_unicode != ((spec.needs & kGlyphsUnicode) != 0)) {
      return false;
    }
    std::size_t at = i;
    for (std::size_t step = 0; step < kModes.size() && kModes[at].needs != 0; ++step) {
      at = static_cast<std::size_t>(kModes[at].fallback);
    }
    if (kModes[at].needs != 0) {
      return false;
    }
  }
  return true;
}
static_assert(well_formed(), "the mode table: rows in order, and every fallback chain ends");

}  // namespace

const std::array<ModeSpec, 5>& render_modes() {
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
  const unsigned shown = unicode ? kAllGlyphs : 0U;
  int index = static_cast<int>(mode);
  for (int tried = 0; tried < count; ++tried) {
    index = ((index + steps) % count + count) % count;
    if ((render_modes()[static_cast<std::size_t>(index)].needs & ~shown) == 0) {
      return static_cast<RenderMode>(index);
    }
  }
  return RenderMode::Text;
}

RenderMode showable_mode(RenderMode mode, unsigned shown) {
  while ((mode_spec(mode).needs & ~shown) != 0) {
    mode = mode_spec(mode).fallback;  // ends: well_formed()
  }
  return mode;
}

RasterGeometry pixel_grid(CellGrid cells, RenderMode mode) {
  const ModeSpec& spec = mode_spec(mode);
  return {std::max(0, cells.columns) * spec.pixels_wide, std::max(0, cells.rows) * spec.pixels_tall,
          cells.cell_aspect * spec.pixels_wide / spec.pixels_tall,
          static_cast<double>(spec.pixels_wide), static_cast<double>(spec.pixels_tall)};
}

}  // namespace donut
