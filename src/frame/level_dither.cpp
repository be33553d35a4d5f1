// SPDX-License-Identifier: MIT
#include "donut/frame/level_dither.hpp"

#include <algorithm>
#include <cmath>

#include "donut/frame/blue_noise.hpp"

namespace donut {
namespace {

constexpr int kRanks = kBlueNoiseSize * kBlueNoiseSize;
// Where a cell's background reads the map: half a map away from its foreground.
constexpr int kLayerOffset = kBlueNoiseSize / 2;

}  // namespace

LevelDither::LevelDither(const std::vector<int>& levels, const std::vector<int>& targets)
    : levels_(levels.size()) {
  if (levels.empty() || targets.empty()) {
    levels_ = 0;
    return;
  }
  std::vector<double> lights;
  lights.reserve(levels.size());
  for (int rgb : levels) {
    lights.push_back(luminance_of(rgb));
  }
  for (std::size_t shade = 0; shade < 256; ++shade) {
    const double wanted =
        luminance_of(targets[palette_level(static_cast<std::uint8_t>(shade), targets.size())]);
    // The last level at or below the colour wanted (the first where all are above it).
    std::size_t below = 0;
    while (below + 1 < lights.size() && lights[below + 1] <= wanted) {
      ++below;
    }
    double share = 0.0;
    if (below + 1 < lights.size() && wanted > lights[below]) {
      share = (wanted - lights[below]) / (lights[below + 1] - lights[below]);
    }
    below_[shade] = static_cast<std::uint16_t>(below);
    share_[shade] = static_cast<std::uint16_t>(std::lround(std::clamp(share, 0.0, 1.0) * kRanks));
  }
}

std::size_t LevelDither::level(std::uint8_t shade, int x, int y, int layer) const {
  const int offset = layer * kLayerOffset;
  const std::size_t below = below_[shade];
  return blue_noise_rank(x + offset, y + offset) < share_[shade] ? below + 1 : below;
}

LevelDither dither_for(std::size_t palette, const std::vector<PaletteColour>& levels,
                       ColourDepth depth) {
  if (depth != ColourDepth::Indexed || palette >= colour_palettes().size() ||
      colour_palettes()[palette].terminal_colours || levels.size() < 2) {
    return {};
  }
  std::vector<int> rgbs;
  rgbs.reserve(levels.size());
  for (const PaletteColour& colour : levels) {
    rgbs.push_back(xterm_rgb(static_cast<short>(colour.value)));
  }
  return {rgbs, colour_palettes()[palette].colours24};
}

}  // namespace donut
