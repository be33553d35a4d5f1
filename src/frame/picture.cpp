// SPDX-License-Identifier: MIT
#include "donut/frame/picture.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/frame/composers.hpp"

namespace donut {
namespace {

constexpr int kWhite = 0xFFFFFF;
constexpr int kBlack = 0x000000;

struct CellColours {
  int drawn;
  int rest;
};

// A shade's colour: through the palette's 24-bit levels, or grey without a palette.
int colour_of(std::int16_t shade, const std::vector<PaletteColour>& levels) {
  const auto level = static_cast<std::uint8_t>(shade);
  if (levels.empty()) {
    return level << 16 | level << 8 | level;
  }
  return levels[palette_level(level, levels.size())].value;
}

CellColours colours_of(const Cell& cell, RenderMode mode,
                       const std::vector<PaletteColour>& levels) {
  const bool has_background = cell.background >= 0;
  const int rest = has_background ? colour_of(cell.background, levels) : kBlack;
  if (cell.foreground >= 0 && (!levels.empty() || mode == RenderMode::Text)) {
    return {colour_of(cell.foreground, levels), rest};
  }
  // No foreground shade: plain (white), or the terminal's background on the shade (reverse).
  return {has_background ? kBlack : kWhite, rest};
}

void fill(RgbImage& image, int left, int top, int width, int height, int colour) {
  for (int y = top; y < top + height; ++y) {
    std::uint8_t* pixel = image.pixels.data() +
                          3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                               static_cast<std::size_t>(left));
    for (int x = 0; x < width; ++x, pixel += 3) {
      pixel[0] = static_cast<std::uint8_t>(colour >> 16);
      pixel[1] = static_cast<std::uint8_t>(colour >> 8);
      pixel[2] = static_cast<std::uint8_t>(colour);
    }
  }
}

}  // namespace

unsigned pixels_drawn(char32_t glyph, RenderMode mode) {
  using Glyph = char32_t (*)(unsigned);
  constexpr std::array<Glyph, 5> kGlyphs = {nullptr, half_glyph, quadrant_glyph, sextant_glyph,
                                            braille_glyph};
  const Glyph glyph_of = kGlyphs[static_cast<std::size_t>(mode)];
  if (glyph_of == nullptr) {
    return glyph == U' ' ? 0U : 1U;
  }
  const ModeSpec& spec = mode_spec(mode);
  const unsigned patterns = 1U << static_cast<unsigned>(spec.pixels_wide * spec.pixels_tall);
  for (unsigned pattern = 0; pattern < patterns; ++pattern) {
    if (glyph_of(pattern) == glyph) {
      return pattern;
    }
  }
  return 0;
}

RgbImage picture_of(const CellFrame& frame, RenderMode mode, std::size_t palette) {
  const std::vector<PaletteColour> levels =
      palette == kPaletteOff ? std::vector<PaletteColour>{}
                             : palette_colours(colour_palettes()[palette], ColourDepth::Direct);
  const ModeSpec& spec = mode_spec(mode);
  const int wide = kPictureCellWidth / spec.pixels_wide;
  const int tall = kPictureCellHeight / spec.pixels_tall;
  RgbImage image{frame.width() * kPictureCellWidth, frame.height() * kPictureCellHeight, {}};
  image.pixels.resize(3 * static_cast<std::size_t>(image.width) *
                      static_cast<std::size_t>(image.height));
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const Cell& cell = frame.at(x, y);
      const CellColours colours = colours_of(cell, mode, levels);
      const unsigned drawn = pixels_drawn(cell.glyph, mode);
      for (int r = 0; r < spec.pixels_tall; ++r) {
        for (int c = 0; c < spec.pixels_wide; ++c) {
          const bool on = (drawn >> static_cast<unsigned>(r * spec.pixels_wide + c) & 1U) != 0;
          fill(image, x * kPictureCellWidth + c * wide, y * kPictureCellHeight + r * tall, wide,
               tall, on ? colours.drawn : colours.rest);
        }
      }
    }
  }
  return image;
}

}  // namespace donut
