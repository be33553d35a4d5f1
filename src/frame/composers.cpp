// SPDX-License-Identifier: MIT
#include "donut/frame/composers.hpp"

#include <array>
#include <bit>

#include "donut/colour/tone.hpp"

namespace donut {
namespace {

// Thresholds 0 to 15 spread so that every level's pixels are evenly scattered.
constexpr std::array<std::array<int, 4>, 4> kBayer = {
    {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}}};

constexpr std::array<char32_t, 16> kQuadrants = {
    U' ',      U'\u2598', U'\u259D', U'\u2580', U'\u2596', U'\u258C', U'\u259E', U'\u259B',
    U'\u2597', U'\u259A', U'\u2590', U'\u259C', U'\u2584', U'\u2599', U'\u259F', U'\u2588'};

// Braille dots in a cell's row-major order: dots 1 and 4 on top, then 2 and 5, 3 and 6, 7 and 8.
constexpr std::array<unsigned, 8> kBrailleDotBits = {0x01, 0x08, 0x02, 0x10,
                                                     0x04, 0x20, 0x40, 0x80};

// The pixels of one cell: which are covered, the luminances shown (linear, as luminance_code()
// gives them) and their shades (perceived lightness), in the cell's row-major order.
template <int kWide, int kTall>
struct CellPixels {
  unsigned covered = 0;
  unsigned covered_above = 0;  // the top row's pixels whose neighbour above is covered
  std::array<std::uint16_t, static_cast<std::size_t>(kWide* kTall)> luminances{};
  std::array<std::uint8_t, static_cast<std::size_t>(kWide* kTall)> shades{};
};

template <int kWide, int kTall>
CellPixels<kWide, kTall> gather(const Raster& raster, int cell_x, int cell_y) {
  CellPixels<kWide, kTall> pixels;
  for (int c = 0; c < kWide && cell_y > 0; ++c) {
    pixels.covered_above |= raster.covered(cell_x * kWide + c, cell_y * kTall - 1)
                                ? 1U << static_cast<unsigned>(c)
                                : 0U;
  }
  for (int r = 0; r < kTall; ++r) {
    for (int c = 0; c < kWide; ++c) {
      const int x = cell_x * kWide + c;
      const int y = cell_y * kTall + r;
      if (raster.covered(x, y)) {
        const int bit = r * kWide + c;
        pixels.covered |= 1U << static_cast<unsigned>(bit);
        const std::uint16_t code = luminance_code(raster.illumination(x, y));
        pixels.luminances[static_cast<std::size_t>(bit)] = code;
        pixels.shades[static_cast<std::size_t>(bit)] = shade_of_luminance(code);
      }
    }
  }
  return pixels;
}

// The shade of the pixels in `pattern` together: their luminances' mean, as light mixes.
template <std::size_t kCount>
std::int16_t mean_shade(const std::array<std::uint16_t, kCount>& luminances, unsigned pattern) {
  int sum = 0;
  int count = 0;
  for (std::size_t bit = 0; bit < kCount; ++bit) {
    if ((pattern >> bit & 1U) != 0) {
      sum += luminances[bit];
      ++count;
    }
  }
  return shade_of_luminance(static_cast<std::uint16_t>((sum + count / 2) / count));
}

// How a cell's pixels become its colours.
enum class Colouring {
  Dither,  // no colour: the dither decides which covered pixels are drawn
  Mean,    // the covered pixels drawn in their mean shade, the rest the terminal's background
  Split,   // as Mean, but a cell covered whole splits into two colours (see coloured_cell)
};

Colouring colouring_of(const CompositionStyle& style, bool can_split) {
  if (!style.colour) {
    return Colouring::Dither;
  }
  return can_split && style.backgrounds ? Colouring::Split : Colouring::Mean;
}

// In colour, the covered pixels draw the glyph in their mean shade and the rest keeps the
// terminal's background; with Split, a cell covered whole splits into its brighter pixels and the
// others, each in its mean shade.
//
// Fonts' block glyphs need not fill the cell: xterm with DejaVu Sans Mono leaves the cell's top
// pixel row out of every block, and the background shows there. So with Split the background
// holds the cell's top row: a cell of one shade is a space on it, and a split cell draws as its
// glyph the group without the top row's brightest pixel. A cell the surface covers in part draws
// its uncovered pixels as a glyph in the terminal's own background colour (foreground kNoShade)
// on the covered pixels' mean where that puts fewer wrong lines at the top than the plain way:
// a wrong line is one unlike both its pixel and the pixel above it. Terminals that draw block
// elements themselves show the same picture.
template <int kWide, int kTall>
Cell coloured_cell(const CellPixels<kWide, kTall>& pixels, char32_t (*glyph)(unsigned),
                   Colouring colouring) {
  constexpr unsigned kWhole = (1U << static_cast<unsigned>(kWide * kTall)) - 1;
  constexpr unsigned kTopRow = (1U << static_cast<unsigned>(kWide)) - 1;
  const std::int16_t mean = mean_shade(pixels.luminances, pixels.covered);
  if (colouring == Colouring::Mean) {
    return {glyph(pixels.covered), mean, kNoShade};
  }
  if (pixels.covered != kWhole) {
    // The top line in the terminal's background is wrong over a covered pixel below a covered
    // one; in the mean's colour, over an empty pixel below an empty one.
    const unsigned top = pixels.covered & kTopRow;
    const int wrong_plain = std::popcount(top & pixels.covered_above);
    const int wrong_reversed = std::popcount(kTopRow & ~top & ~pixels.covered_above);
    return wrong_reversed < wrong_plain ? Cell{glyph(kWhole & ~pixels.covered), kNoShade, mean}
                                        : Cell{glyph(pixels.covered), mean, kNoShade};
  }
  unsigned bright = 0;
  for (std::size_t bit = 0; bit < pixels.shades.size(); ++bit) {
    bright |= pixels.shades[bit] > mean ? 1U << bit : 0U;
  }
  if (bright == 0) {
    return {U' ', kNoShade, mean};  // one shade all over
  }
  std::size_t top = 0;  // the top row's brightest pixel, which the background holds
  for (std::size_t bit = 1; bit < static_cast<std::size_t>(kWide); ++bit) {
    top = pixels.shades[bit] > pixels.shades[top] ? bit : top;
  }
  const unsigned drawn = (bright >> top & 1U) != 0 ? kWhole & ~bright : bright;
  return {glyph(drawn), mean_shade(pixels.luminances, drawn),
          mean_shade(pixels.luminances, kWhole & ~drawn)};
}

// Without colour, the dither decides which covered pixels are drawn.
template <int kWide, int kTall>
Cell dithered_cell(const CellPixels<kWide, kTall>& pixels, int cell_x, int cell_y,
                   char32_t (*glyph)(unsigned)) {
  unsigned pattern = 0;
  for (int r = 0; r < kTall; ++r) {
    for (int c = 0; c < kWide; ++c) {
      const auto bit = static_cast<unsigned>(r * kWide + c);
      if ((pixels.covered >> bit & 1U) != 0 &&
          dithered_on(cell_x * kWide + c, cell_y * kTall + r, pixels.shades[bit])) {
        pattern |= 1U << bit;
      }
    }
  }
  return {glyph(pattern), kNoShade, kNoShade};
}

template <int kWide, int kTall>
void compose_cells(const Raster& raster, Colouring colouring, char32_t (*glyph)(unsigned),
                   CellFrame& frame) {
  frame.resize(raster.width() / kWide, raster.height() / kTall);
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const auto pixels = gather<kWide, kTall>(raster, x, y);
      frame.at(x, y) = pixels.covered == 0              ? Cell{}
                       : colouring == Colouring::Dither ? dithered_cell(pixels, x, y, glyph)
                                                        : coloured_cell(pixels, glyph, colouring);
    }
  }
}

}  // namespace

bool dithered_on(int x, int y, std::uint8_t shade) {
  // The shade mapped onto 16..256, so that 0 keeps the one pixel in sixteen with threshold 0.
  const int level = 16 + shade * 240 / 255;
  return level > kBayer[static_cast<std::size_t>(y & 3)][static_cast<std::size_t>(x & 3)] * 16 + 8;
}

char32_t half_glyph(unsigned pattern) {
  constexpr std::array<char32_t, 4> kHalves = {U' ', U'\u2580', U'\u2584', U'\u2588'};
  return kHalves[pattern & 3U];
}

char32_t quadrant_glyph(unsigned pattern) {
  return kQuadrants[pattern & 15U];
}

char32_t sextant_glyph(unsigned pattern) {
  pattern &= 63U;
  // U+1FB00.. holds the 60 patterns that are not blank, full or a half block, in order.
  constexpr unsigned kLeftHalf = 1 | 4 | 16;
  constexpr unsigned kRightHalf = 2 | 8 | 32;
  switch (pattern) {
    case 0: return U' ';
    case kLeftHalf: return U'\u258C';
    case kRightHalf: return U'\u2590';
    case 63: return U'\u2588';
    default: break;
  }
  const unsigned skipped = 1U + (pattern > kLeftHalf ? 1U : 0U) + (pattern > kRightHalf ? 1U : 0U);
  return U'\U0001FB00' + pattern - skipped;
}

char32_t braille_glyph(unsigned pattern) {
  if ((pattern & 255U) == 0) {
    return U' ';
  }
  unsigned dots = 0;
  for (std::size_t bit = 0; bit < kBrailleDotBits.size(); ++bit) {
    dots |= (pattern >> bit & 1U) != 0 ? kBrailleDotBits[bit] : 0U;
  }
  return U'\u2800' + dots;
}

void compose_text(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  const LuminanceRamp& ramp = *style.ramp;
  frame.resize(raster.width(), raster.height());
  // A pixel is a cell: one pass over the arrays, in the order both are stored.
  const float* depth = raster.depth_data();
  const float* light = raster.illumination_data();
  Cell* cells = frame.cells();
  const std::size_t count =
      static_cast<std::size_t>(frame.width()) * static_cast<std::size_t>(frame.height());
  for (std::size_t i = 0; i < count; ++i) {
    cells[i] = depth[i] == Raster::kEmpty
                   ? Cell{}
                   : Cell{ramp.code_point_for(light[i]), perceived_shade(light[i]), kNoShade};
  }
}

void compose_half(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  compose_cells<1, 2>(raster, colouring_of(style, true), half_glyph, frame);
}

void compose_quadrant(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  compose_cells<2, 2>(raster, colouring_of(style, true), quadrant_glyph, frame);
}

void compose_sextant(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  compose_cells<2, 3>(raster, colouring_of(style, true), sextant_glyph, frame);
}

void compose_braille(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  // Braille draws its dots in one colour: a split would colour the gaps between the dots.
  compose_cells<2, 4>(raster, colouring_of(style, false), braille_glyph, frame);
}

}  // namespace donut
