// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/frame/cell_frame.hpp"
#include "donut/frame/level_dither.hpp"

namespace donut {

// The frame as text with SGR colour sequences, as `cat` shows it in a terminal: each cell's shades
// through `colours` (a palette at `depth`, dimmest first), a reset at the end of every line that
// set a colour. Blank cells keep the terminal's background. `height` lines of `width` cells.
// With a `dither` (made for those colours), the shades are dithered between them.
std::string to_ansi(const CellFrame& frame, const std::vector<PaletteColour>& colours,
                    ColourDepth depth, const LevelDither& dither = {});

// The frame in `palette` (an index into colour_palettes()) at `depth`, as --dump and snapshots
// write it: dithered at 256 colours as the terminal view draws it (see dither_for).
std::string to_ansi(const CellFrame& frame, std::size_t palette, ColourDepth depth);

}  // namespace donut
