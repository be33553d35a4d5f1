#include "donut/palette.hpp"

#include <algorithm>

namespace donut {

const std::vector<ColourPalette>& colour_palettes() {
  using enum Intensity;
  // 8-colour numbers: 1 red, 3 yellow, 4 blue, 6 cyan, 7 white.
  static const std::vector<ColourPalette> palettes = {
      {"off", {}, {}},
      // The dimmest of each still shows on black: unlit surfaces stay visible.
      {"gray", {239, 241, 243, 245, 247, 249, 251, 253, 255}, {{7, Dim}, {7, Normal}, {7, Bold}}},
      {"amber",
       {88, 124, 160, 166, 202, 208, 214, 220, 226, 229},
       {{1, Normal}, {1, Bold}, {3, Normal}, {3, Bold}}},
      {"ice",
       {25, 26, 32, 38, 44, 45, 51, 87, 123, 159, 195},
       {{4, Normal}, {4, Bold}, {6, Normal}, {6, Bold}}},
  };
  return palettes;
}

int xterm_rgb(short index) {
  if (index >= 232) {
    const int gray = 8 + 10 * (index - 232);
    return gray << 16 | gray << 8 | gray;
  }
  const int cube = std::max(0, index - 16);
  const auto level = [](int step) { return step == 0 ? 0 : 55 + 40 * step; };
  return level(cube / 36 % 6) << 16 | level(cube / 6 % 6) << 8 | level(cube % 6);
}

std::size_t find_palette(std::string_view name) {
  if (name == "grey") {
    name = "gray";
  }
  const auto& palettes = colour_palettes();
  const auto found = std::find_if(palettes.begin(), palettes.end(),
                                  [name](const ColourPalette& p) { return p.name == name; });
  return static_cast<std::size_t>(found - palettes.begin());
}

}  // namespace donut
