// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>

#include "donut/files/png.hpp"
#include "donut/frame/cell_frame.hpp"
#include "donut/scene/render_mode.hpp"

namespace donut {

// A cell of the picture in pixels: as wide and tall as a terminal's cell is, about, and divided
// evenly by every mode's pixels (1x1, 1x2, 2x2, 2x3, 2x4), so that half blocks and braille dots
// are squares.
inline constexpr int kPictureCellWidth = 12;
inline constexpr int kPictureCellHeight = 24;

// `frame` (drawn in `mode`) as the picture it shows: each of the mode's pixels in a cell a block
// of its colour, the shades through `palette` (an index into colour_palettes()) in 24-bit colour;
// text mode's cells each in the colour of its glyph (black where blank). Without a palette a
// drawn pixel is white, and a text cell the grey of its brightness; the terminal's own background
// is black.
RgbImage picture_of(const CellFrame& frame, RenderMode mode, std::size_t palette);

// Which of the mode's pixels `glyph` draws, as the composers' patterns (bit r * wide + c); for
// text mode 1 unless the glyph is blank.
unsigned pixels_drawn(char32_t glyph, RenderMode mode);

}  // namespace donut
