#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace donut {

// Colours for the glyphs by brightness, dimmest first: xterm's 256-colour numbers, and a coarser
// version for 8-colour terminals (colour 0-7, and whether to make it bold/bright). The first
// palette, "off", has none: the terminal's own colours.
struct PaletteColour8 {
  short colour;
  bool bold;
};

struct ColourPalette {
  std::string_view name;
  std::vector<short> colours256;
  std::vector<PaletteColour8> colours8;
};

const std::vector<ColourPalette>& colour_palettes();

// The palette called `name`, or colour_palettes().size() when there is none.
std::size_t find_palette(std::string_view name);

// Which of `levels` colours a cell of brightness `shade` (0 to 255) takes.
inline std::size_t palette_level(std::uint8_t shade, std::size_t levels) {
  return levels == 0 ? 0 : shade * levels / 256;
}

}  // namespace donut
