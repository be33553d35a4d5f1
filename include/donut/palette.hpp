// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace donut {

// Colours for the picture by brightness, dimmest first, made for a dark background, in three
// depths: xterm's 256-colour numbers (through the colour cube and the gray ramp), 24-bit colours
// interpolated through those, and a coarser set for 8-colour terminals (colour 0-7 drawn dim,
// normal or bold). The first palette, "off", has none: the terminal's own colours.
enum class Intensity { Dim, Normal, Bold };

struct PaletteColour8 {
  short colour;
  Intensity intensity;
};

struct ColourPalette {
  std::string_view name;
  std::vector<short> colours256;
  std::vector<PaletteColour8> colours8;
};

const std::vector<ColourPalette>& colour_palettes();
inline constexpr std::size_t kPaletteOff = 0;  // the first palette: no colours

// The palette called `name` ("grey" is gray), or colour_palettes().size() when there is none.
std::size_t find_palette(std::string_view name);

// xterm's colour `index` (16 to 255) as 0xRRGGBB, for terminals that take direct colours:
// 16-231 a 6x6x6 cube, 232-255 a gray ramp.
int xterm_rgb(short index);

// What a terminal takes: 8 colours, 256 numbered ones, or any 24-bit colour.
enum class ColourDepth { Eight, Indexed, Direct };

// 24-bit colour where the environment announces it: COLORTERM=truecolor or 24bit, as terminals
// set it (also under TERM=xterm-256color, whose terminfo says 256).
bool announces_direct_colour(const char* colorterm);

inline constexpr std::size_t kDirectLevels = 32;

// One colour of a palette at a depth: a colour 0-7 with its intensity, an xterm number, or
// 0xRRGGBB.
struct PaletteColour {
  int value = 0;
  Intensity intensity = Intensity::Normal;
};

// A palette's colours at `depth`, dimmest first.
std::vector<PaletteColour> palette_colours(const ColourPalette& palette, ColourDepth depth);

// `most` of `colours`, picked evenly from the dimmest to the brightest (a terminal with few
// colour pairs); all of them when there are no more than that.
std::vector<PaletteColour> evenly_picked(const std::vector<PaletteColour>& colours,
                                         std::size_t most);

// Which of `levels` colours a cell of brightness `shade` (0 to 255) takes.
inline std::size_t palette_level(std::uint8_t shade, std::size_t levels) {
  return levels == 0 ? 0 : shade * levels / 256;
}

// The SGR parameters that draw `colour` as the foreground (or the background), as in
// "\x1b[" + parameters + "m": 31;1, 38;5;208 or 38;2;255;135;0.
void append_sgr(const PaletteColour& colour, ColourDepth depth, bool background, std::string& out);

}  // namespace donut
