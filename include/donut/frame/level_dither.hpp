// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "donut/colour/palette.hpp"

namespace donut {

// The dither between neighbouring levels of a palette at 256 colours. There a shade's 24-bit
// colour mostly falls between two of the xterm colours the palette takes, and rounding it to
// one of them puts neighbouring shades on the same colour: bands. Instead each shade has the
// level below its 24-bit colour and the share of cells that take the level above, so that a
// flat shade shows, on average, that colour's luminance (linear light); which cells take it is
// the blue-noise map's (blue_noise.hpp), fixed to the screen, so that the grain stays put as the
// donut turns.
class LevelDither {
 public:
  LevelDither() = default;
  // Between `levels` (0xRRGGBB, dimmest first) towards `targets` (0xRRGGBB, dimmest first: the
  // shade s stands for targets[palette_level(s, targets.size())]).
  LevelDither(const std::vector<int>& levels, const std::vector<int>& targets);

  bool empty() const { return levels_ == 0; }
  // The level (of the `levels` given) of a cell of `shade` at (x, y); `layer` 1 for a cell's
  // background, so that its grain is not its foreground's.
  std::size_t level(std::uint8_t shade, int x, int y, int layer = 0) const;

 private:
  std::size_t levels_ = 0;
  std::array<std::uint16_t, 256> below_{};  // the level below each shade's colour
  std::array<std::uint16_t, 256> share_{};  // of the blue-noise map's ranks, that take the next
};

// The dither for `palette` (an index into colour_palettes()) drawn with `levels` of it at
// `depth`: only at 256 colours, and not for the terminal's own colours (whose colours are the
// terminal's to choose); empty otherwise.
LevelDither dither_for(std::size_t palette, const std::vector<PaletteColour>& levels,
                       ColourDepth depth);

}  // namespace donut
