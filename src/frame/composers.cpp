// SPDX-License-Identifier: MIT
#include "donut/frame/composers.hpp"

#include <algorithm>
#include <array>
#include <bit>

#include "donut/colour/tone.hpp"
#include "donut/frame/blue_noise.hpp"

namespace donut {
namespace {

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
  std::array<std::uint8_t, static_cast<std::size_t>(kWide)> shades_above{};
  std::array<std::uint8_t, static_cast<std::size_t>(kWide* kTall)> shades{};
};

template <int kWide, int kTall>
CellPixels<kWide, kTall> gather(const Raster& raster, int cell_x, int cell_y) {
  CellPixels<kWide, kTall> pixels;
  for (int c = 0; c < kWide && cell_y > 0; ++c) {
    const int x = cell_x * kWide + c;
    const int y = cell_y * kTall - 1;
    if (raster.covered(x, y)) {
      pixels.covered_above |= 1U << static_cast<unsigned>(c);
      pixels.shades_above[static_cast<std::size_t>(c)] =
          shade_of_luminance(luminance_code(raster.illumination(x, y)));
    }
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
  Dots,    // as Mean, but a cell covered whole has its dots brighter on a dimmer background
};

// With backgrounds, `whole` (Split or Dots) for a cell the surface covers whole.
Colouring colouring_of(const CompositionStyle& style, Colouring whole) {
  if (!style.colour) {
    return Colouring::Dither;
  }
  return style.backgrounds ? whole : Colouring::Mean;
}

// Braille's dots cover about a fifth of a cell (2x2 of 9x19 pixels each in DejaVu Sans Mono):
// drawn in the cell's mean shade alone, the picture reads at a fifth of the half blocks'. So a
// cell takes a background a little dimmer than its mean and its dots brighter: measured on
// screenshots (tests/screenshot), braille then reads as bright as half blocks. A cell the surface
// covers in part (the outline) takes that background's lightness times the square of the share
// it covers: without one, a cell at the edge went from dots on black to a lit cell when it
// gained its last pixel, and the outline flickered from cell to cell as the donut turned. Mixed
// as light (the uncovered pixels black), or in proportion to the share, a cell with a few dots
// would be a dim lit box, and the outline and the hole would be squared off into cells; squared,
// such a cell stays dots on black, and one with a pixel or two left out nearly whole.
constexpr int kDotsBackground = 95;  // percent of the mean shade
constexpr int kDotsLift = 50;        // percent of the way from the mean shade to white
// Dimmer than this, the terminal's own background: a palette's dimmest colour need not be black,
// and a cell with a dot or two in it would show as a box.
constexpr int kFaintestBackground = 24;

std::int16_t brighter_dots(std::int16_t mean) {
  return static_cast<std::int16_t>(mean + (255 - mean) * kDotsLift / 100);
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
  if (colouring == Colouring::Dots) {
    constexpr int kPixels = kWide * kTall;
    const int covered = std::popcount(pixels.covered);
    const int background = mean * kDotsBackground * covered * covered / (100 * kPixels * kPixels);
    return {glyph(pixels.covered), brighter_dots(mean),
            background < kFaintestBackground ? kNoShade : static_cast<std::int16_t>(background)};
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

// Without colour, the dither decides which covered pixels are drawn. A block glyph in a font
// that leaves the cell's top pixel row out shows a dark line there over drawn pixels below drawn
// ones; reversed (kReversed) the line is drawn, wrong over undrawn pixels below undrawn ones. Of
// the two, the way with fewer such pixels (the plain way when even).
template <int kWide, int kTall>
Cell dithered_cell(const CellPixels<kWide, kTall>& pixels, int cell_x, int cell_y,
                   char32_t (*glyph)(unsigned), bool blocks) {
  constexpr unsigned kTopRow = (1U << static_cast<unsigned>(kWide)) - 1;
  unsigned pattern = 0;
  unsigned above = 0;
  for (int c = 0; c < kWide; ++c) {
    const auto bit = static_cast<unsigned>(c);
    if ((pixels.covered_above >> bit & 1U) != 0 &&
        dithered_on(cell_x * kWide + c, cell_y * kTall - 1,
                    pixels.shades_above[static_cast<std::size_t>(c)])) {
      above |= 1U << bit;
    }
  }
  for (int r = 0; r < kTall; ++r) {
    for (int c = 0; c < kWide; ++c) {
      const auto bit = static_cast<unsigned>(r * kWide + c);
      if ((pixels.covered >> bit & 1U) != 0 &&
          dithered_on(cell_x * kWide + c, cell_y * kTall + r, pixels.shades[bit])) {
        pattern |= 1U << bit;
      }
    }
  }
  // Two covered columns, each like the pixel above it, one drawn and one not: either way one
  // line is wrong. The top row's two pixels trade places, which keeps the cell's share of drawn
  // pixels and leaves each unlike the pixel above it, so that neither way shows a wrong line.
  if (blocks && kWide == 2 && (pixels.covered & kTopRow) == kTopRow &&
      (pattern & kTopRow) == above && std::popcount(above) == 1) {
    pattern ^= kTopRow;
  }
  const unsigned top = pattern & kTopRow;
  const bool reversed =
      blocks && std::popcount(kTopRow & ~top & ~above) < std::popcount(top & above);
  return {glyph(pattern), kNoShade, reversed ? kReversed : kNoShade};
}

template <int kWide, int kTall>
void compose_cells(const Raster& raster, Colouring colouring, char32_t (*glyph)(unsigned),
                   CellFrame& frame) {
  const bool blocks = glyph != braille_glyph;
  frame.resize(raster.width() / kWide, raster.height() / kTall);
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const auto pixels = gather<kWide, kTall>(raster, x, y);
      frame.at(x, y) = pixels.covered == 0              ? Cell{}
                       : colouring == Colouring::Dither ? dithered_cell(pixels, x, y, glyph, blocks)
                                                        : coloured_cell(pixels, glyph, colouring);
    }
  }
}

}  // namespace

bool dithered_on(int x, int y, std::uint8_t shade) {
  // The shade mapped onto 16..256 sixteenths of the pixels of the map, so that 0 keeps one in
  // sixteen: the pixels of lower rank than that share.
  constexpr int kRanks = kBlueNoiseSize * kBlueNoiseSize;
  const int level = 16 + shade * 240 / 255;
  return blue_noise_rank(x, y) * 256 < level * kRanks;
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

char32_t reversed_block(char32_t glyph) {
  const auto* quadrant = std::find(kQuadrants.begin(), kQuadrants.end(), glyph);
  if (quadrant != kQuadrants.end()) {
    return kQuadrants[static_cast<std::size_t>(kQuadrants.end() - 1 - quadrant)];
  }
  if (glyph < U'\U0001FB00' || glyph > U'\U0001FB3B') {
    return glyph;
  }
  // sextant_glyph backwards: the 60 patterns without the blank, the left half and the right half.
  unsigned pattern = glyph - U'\U0001FB00' + 1U;
  pattern += pattern >= 21U ? 1U : 0U;
  pattern += pattern >= 42U ? 1U : 0U;
  return sextant_glyph(63U & ~pattern);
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
  compose_cells<1, 2>(raster, colouring_of(style, Colouring::Split), half_glyph, frame);
}

void compose_quadrant(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  compose_cells<2, 2>(raster, colouring_of(style, Colouring::Split), quadrant_glyph, frame);
}

void compose_sextant(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  compose_cells<2, 3>(raster, colouring_of(style, Colouring::Split), sextant_glyph, frame);
}

void compose_braille(const Raster& raster, const CompositionStyle& style, CellFrame& frame) {
  // Braille's dots in one colour (a split would colour the gaps between them), lifted.
  compose_cells<2, 4>(raster, colouring_of(style, Colouring::Dots), braille_glyph, frame);
}

}  // namespace donut
