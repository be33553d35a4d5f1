#include "donut/palette.hpp"

#include <algorithm>

namespace donut {

const std::vector<ColourPalette>& colour_palettes() {
  // 8-colour numbers: 0 black, 1 red, 3 yellow, 4 blue, 6 cyan, 7 white.
  static const std::vector<ColourPalette> palettes = {
      {"off", {}, {}},
      {"gray",
       {237, 239, 241, 243, 245, 247, 249, 251, 253, 255},
       {{0, true}, {7, false}, {7, true}}},
      {"amber",
       {52, 88, 124, 160, 166, 202, 208, 214, 220, 226, 229},
       {{1, false}, {1, true}, {3, false}, {3, true}}},
      {"ice",
       {17, 18, 19, 20, 26, 32, 38, 44, 45, 87, 123, 159, 195},
       {{4, false}, {4, true}, {6, false}, {6, true}}},
  };
  return palettes;
}

std::size_t find_palette(std::string_view name) {
  const auto& palettes = colour_palettes();
  const auto found = std::find_if(palettes.begin(), palettes.end(),
                                  [name](const ColourPalette& p) { return p.name == name; });
  return static_cast<std::size_t>(found - palettes.begin());
}

}  // namespace donut
