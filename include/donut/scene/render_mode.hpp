// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "donut/scene/projection.hpp"

namespace donut {

// How terminal cells show the raster: text mode draws one pixel a cell through the ramp, the
// others several through block elements or braille dots.
enum class RenderMode { Text, Half, Quadrant, Sextant, Braille };

// A terminal's cells: what the view measures, before any mode's pixels.
struct CellGrid {
  int columns = 0;
  int rows = 0;
  double cell_aspect = 2.0;  // a cell's height over its width

  friend constexpr bool operator==(const CellGrid&, const CellGrid&) = default;
};
// The smallest grid with room for a picture: --size refuses less, and a terminal that is
// smaller shows "too small".
inline constexpr int kMinFrameWidth = 12;
inline constexpr int kMinFrameHeight = 5;

// The glyphs beyond ASCII that modes draw with; a terminal shows some of them (a set of these).
enum GlyphSet : unsigned {
  kGlyphsUnicode = 1U << 0U,   // any glyph outside ASCII: a UTF-8 locale
  kGlyphsSextants = 1U << 1U,  // Unicode 13's sextant blocks, which many fonts still lack
  kGlyphsBraille = 1U << 2U,   // the braille patterns
};
inline constexpr unsigned kAllGlyphs = kGlyphsUnicode | kGlyphsSextants | kGlyphsBraille;

// One row of the mode table: the option, the key, the help, the fallback and the sampling all
// read it. How a mode turns pixels into cells (its composer and glyphs) is the frame layer's
// (mode_drawing.hpp), so the model needs nothing of it.
struct ModeSpec {
  RenderMode mode;
  std::string_view name;
  int pixels_wide;  // per cell
  int pixels_tall;
  bool needs_unicode;  // glyphs outside ASCII: a UTF-8 locale only
  unsigned needs;      // the glyph sets it draws with (kGlyphsUnicode with any of them)
  // What it falls back to where the terminal cannot show it (a mode with fewer pixels a cell, at
  // last text), as notcurses' blitter sets decay: braille, sextant, quadrant, half, text.
  RenderMode fallback;
  // The automatic density's sample limit: more pixels a cell need more samples to leave no
  // holes (at 400x150 cells braille needs about 9.6 million).
  std::int64_t max_samples;
};

const std::array<ModeSpec, 5>& render_modes();
const ModeSpec& mode_spec(RenderMode mode);
std::optional<RenderMode> find_mode(std::string_view name);
// The mode `steps` (+1 or -1) along the table, skipping those that need Unicode when
// `unicode` is false.
RenderMode next_mode(RenderMode mode, int steps, bool unicode);

// The first mode along `mode`'s fallback chain that draws with the glyph sets in `shown` alone:
// `mode` itself where it can; text (which needs none) at the end of every chain.
RenderMode showable_mode(RenderMode mode, unsigned shown);

// The raster behind `cells` in `mode`: the cells times the mode's pixels, pixels shaped by the
// cell's aspect, and a margin of one cell on every side.
RasterGeometry pixel_grid(CellGrid cells, RenderMode mode);

}  // namespace donut
