#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace donut {

// Colours for the glyphs by brightness, dimmest first, made for a dark background: xterm's
// 256-colour numbers, and a coarser version for 8-colour terminals (colour 0-7 drawn dim,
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

// Which of `levels` colours a cell of brightness `shade` (0 to 255) takes.
inline std::size_t palette_level(std::uint8_t shade, std::size_t levels) {
  return levels == 0 ? 0 : shade * levels / 256;
}

}  // namespace donut
