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

// One row of the mode table: the option, the key, the help, the fallback and the sampling all
// read it. How a mode turns pixels into cells (its composer and glyphs) is the frame layer's
// (mode_drawing.hpp), so the model needs nothing of it.
struct ModeSpec {
  RenderMode mode;
  std::string_view name;
  int pixels_wide;  // per cell
  int pixels_tall;
  bool needs_unicode;  // glyphs outside ASCII: a UTF-8 locale only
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

// The raster behind `cells` in `mode`: the cells times the mode's pixels, pixels shaped by the
// cell's aspect, and a margin of one cell on every side.
RasterGeometry pixel_grid(CellGrid cells, RenderMode mode);

}  // namespace donut
