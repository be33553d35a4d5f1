// SPDX-License-Identifier: MIT
#include "donut/palette.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace donut {
namespace {

int channel(int rgb, int shift) {
  return rgb >> shift & 0xFF;
}

// The colour a fraction `at` (0 to 1) of the way along the 256-colour list, each step of the
// list an equal part of the way.
int interpolated_rgb(const std::vector<short>& colours, double at) {
  const double position = at * static_cast<double>(colours.size() - 1);
  const auto below = std::min(static_cast<std::size_t>(position), colours.size() - 2);
  const double fraction = position - static_cast<double>(below);
  const int from = xterm_rgb(colours[below]);
  const int to = xterm_rgb(colours[below + 1]);
  int rgb = 0;
  for (int shift : {16, 8, 0}) {
    const double value =
        channel(from, shift) + fraction * (channel(to, shift) - channel(from, shift));
    rgb |= static_cast<int>(std::lround(value)) << shift;
  }
  return rgb;
}

}  // namespace

const std::vector<ColourPalette>& colour_palettes() {
  using enum Intensity;
  // 8-colour numbers: 1 red, 3 yellow, 4 blue, 6 cyan, 7 white. The 256-colour lists brighten
  // step by step (luma) from a colour that still shows on black.
  static const std::vector<ColourPalette> palettes = {
      {"off", {}, {}},
      {"gray",
       {237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253, 254,
        255},
       {{7, Dim}, {7, Normal}, {7, Bold}}},
      {"amber",
       {88, 124, 160, 196, 130, 166, 202, 172, 208, 178, 214, 220, 221, 226, 227, 228, 229, 230},
       {{1, Normal}, {1, Bold}, {3, Normal}, {3, Bold}}},
      {"ice",
       {24, 25, 26, 31, 32, 33, 38, 39, 44, 45, 81, 51, 87, 123, 159, 195},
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

bool announces_direct_colour(const char* colorterm) {
  return colorterm != nullptr &&
         (std::strcmp(colorterm, "truecolor") == 0 || std::strcmp(colorterm, "24bit") == 0);
}

std::vector<PaletteColour> palette_colours(const ColourPalette& palette, ColourDepth depth) {
  std::vector<PaletteColour> all;
  switch (depth) {
    case ColourDepth::Eight:
      for (const PaletteColour8& colour : palette.colours8) {
        all.push_back({colour.colour, colour.intensity});
      }
      break;
    case ColourDepth::Indexed:
      for (short colour : palette.colours256) {
        all.push_back({colour});
      }
      break;
    case ColourDepth::Direct:
      if (palette.colours256.size() >= 2) {
        for (std::size_t i = 0; i < kDirectLevels; ++i) {
          all.push_back(
              {interpolated_rgb(palette.colours256, static_cast<double>(i) / (kDirectLevels - 1))});
        }
      }
      break;
  }
  return all;
}

std::vector<PaletteColour> evenly_picked(const std::vector<PaletteColour>& colours,
                                         std::size_t most) {
  if (colours.size() <= most) {
    return colours;
  }
  std::vector<PaletteColour> picked;
  for (std::size_t i = 0; i < most; ++i) {
    picked.push_back(
        colours[most == 1 ? colours.size() - 1 : i * (colours.size() - 1) / (most - 1)]);
  }
  return picked;
}

void append_sgr(const PaletteColour& colour, ColourDepth depth, bool background, std::string& out) {
  switch (depth) {
    case ColourDepth::Eight:
      out += background ? '4' : '3';
      out += static_cast<char>('0' + colour.value);
      if (!background && colour.intensity != Intensity::Normal) {
        out += colour.intensity == Intensity::Bold ? ";1" : ";2";
      }
      return;
    case ColourDepth::Indexed:
      out += background ? "48;5;" : "38;5;";
      out += std::to_string(colour.value);
      return;
    case ColourDepth::Direct:
      out += background ? "48;2;" : "38;2;";
      out += std::to_string(channel(colour.value, 16)) + ';' +
             std::to_string(channel(colour.value, 8)) + ';' +
             std::to_string(channel(colour.value, 0));
      return;
  }
}

}  // namespace donut
