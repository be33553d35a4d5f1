// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "donut/composers.hpp"

namespace donut {
namespace {

// A raster of `width` x `height` pixels; `shade` says each pixel's brightness (0 to 255) or
// -1 for no surface.
template <typename Shade>
Raster raster_of(int width, int height, Shade shade) {
  Raster raster({width, height, 1.0});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int value = shade(x, y);
      if (value >= 0) {
        raster.plot(raster.index(x, y), 1.0F, static_cast<float>(value) / 255.0F);
      }
    }
  }
  return raster;
}

TEST(ShadeOf, MapsBrightnessOntoZeroTo255) {
  EXPECT_EQ(shade_of(1.0F), 255);
  EXPECT_EQ(shade_of(7.0F), 255);
  EXPECT_EQ(shade_of(0.5F), 128);
  EXPECT_EQ(shade_of(0.0F), 0);
  EXPECT_EQ(shade_of(-0.3F), 0);
  EXPECT_EQ(shade_of(std::nanf("")), 0);
  for (int shade = 0; shade < 256; ++shade) {
    EXPECT_EQ(shade_of(static_cast<float>(shade) / 255.0F), shade);
  }
}

TEST(Dither, KeepsTheMeanBrightnessAndEvenAnUnlitSurfaceShows) {
  double previous = 0.0;
  for (int shade = 0; shade < 256; ++shade) {
    int on = 0;
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x) {
        on += dithered_on(x + 3, y + 5, static_cast<std::uint8_t>(shade)) ? 1 : 0;
      }
    }
    const double fraction = on / 256.0;
    // One pixel in sixteen at 0, all at 255, evenly between.
    const double wanted = (1.0 + 15.0 * shade / 255.0) / 16.0;
    EXPECT_NEAR(fraction, wanted, 1.0 / 16.0) << "shade " << shade;
    EXPECT_GE(fraction, previous) << "shade " << shade;
    previous = fraction;
  }
  EXPECT_TRUE(dithered_on(0, 0, 0));
  EXPECT_FALSE(dithered_on(1, 0, 0));
}

TEST(Dither, SpreadsTheDrawnPixelsOfAMiddleShadeEvenly) {
  // Half brightness draws about half the pixels of every 2x2 block, not a solid half.
  for (int y = 0; y < 8; y += 2) {
    for (int x = 0; x < 8; x += 2) {
      int on = 0;
      for (int k = 0; k < 4; ++k) {
        on += dithered_on(x + k % 2, y + k / 2, 120) ? 1 : 0;
      }
      EXPECT_TRUE(on == 2) << x << "," << y;
    }
  }
}

TEST(HalfBlocks, ColourIsExactTheUpperPixelAndTheLowerOne) {
  const CompositionStyle colour{nullptr, true};
  for (int upper : {-1, 0, 40, 200, 255}) {
    for (int lower : {-1, 0, 40, 200, 255}) {
      CellFrame frame;
      compose_half(raster_of(1, 2, [&](int, int y) { return y == 0 ? upper : lower; }), colour,
                   frame);
      ASSERT_EQ(frame.width(), 1);
      ASSERT_EQ(frame.height(), 1);
      const Cell cell = frame.at(0, 0);
      if (upper < 0 && lower < 0) {
        EXPECT_EQ(cell, Cell{});
      } else if (lower < 0) {
        EXPECT_EQ(cell, (Cell{U'\u2580', static_cast<std::int16_t>(upper), kNoShade}));
      } else if (upper < 0) {
        EXPECT_EQ(cell, (Cell{U'\u2584', static_cast<std::int16_t>(lower), kNoShade}));
      } else if (upper == lower) {
        EXPECT_EQ(cell, (Cell{U'\u2588', static_cast<std::int16_t>(upper), kNoShade}));
      } else {
        // The brighter half draws the glyph, the other is the background: both exact.
        const bool upper_brighter = upper > lower;
        EXPECT_EQ(cell.glyph, upper_brighter ? U'\u2580' : U'\u2584');
        EXPECT_EQ(cell.foreground, std::max(upper, lower));
        EXPECT_EQ(cell.background, std::min(upper, lower));
      }
    }
  }
}

TEST(Blocks, AWholeCellSplitsIntoItsBrighterPixelsAndTheRestEachInItsMean) {
  // Quadrants 10, 30 on top, 200, 220 below: the lower half is the glyph.
  const int shades[2][2] = {{10, 30}, {200, 220}};
  CellFrame frame;
  compose_quadrant(raster_of(2, 2, [&](int x, int y) { return shades[y][x]; }), {nullptr, true},
                   frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2584', 210, 20}));
  // Without background colours (an 8-colour terminal) the cell is whole, in the mean of all.
  compose_quadrant(raster_of(2, 2, [&](int x, int y) { return shades[y][x]; }),
                   {nullptr, true, false}, frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2588', 115, kNoShade}));
  // A cell partly covered draws its covered pixels in their mean; the rest is the terminal's.
  const int partial[3][2] = {{-1, 90}, {-1, 100}, {-1, 111}};
  compose_sextant(raster_of(2, 3, [&](int x, int y) { return partial[y][x]; }), {nullptr, true},
                  frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2590', 100, kNoShade}));
}

TEST(Braille, InColourEveryCoveredDotIsDrawnInTheMeanShade) {
  CellFrame frame;
  compose_braille(raster_of(2, 4, [](int x, int y) { return x == 0 ? 100 + 10 * y : -1; }),
                  {nullptr, true}, frame);
  // Dots 1, 2, 3 and 7: the left column.
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2847', 115, kNoShade}));
}

TEST(Braille, WithoutColourTheDitherDecidesAndNothingIsColoured) {
  // A bright surface: every dot; an unlit one: at most the dither's one in sixteen.
  CellFrame frame;
  compose_braille(raster_of(8, 8, [](int, int) { return 255; }), {nullptr, false}, frame);
  ASSERT_EQ(frame.width(), 4);
  ASSERT_EQ(frame.height(), 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(frame.at(x, y), (Cell{U'\u28FF', kNoShade, kNoShade}));
    }
  }
  compose_braille(raster_of(8, 8, [](int, int) { return 0; }), {nullptr, false}, frame);
  int dots = 0;
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      const char32_t glyph = frame.at(x, y).glyph;
      dots += glyph == U' ' ? 0 : __builtin_popcount(glyph - U'\u2800');
    }
  }
  EXPECT_EQ(dots, 64 / 16);
}

TEST(Blocks, NoSurfaceIsABlankCellInEveryComposer) {
  const Raster empty({8, 12, 1.0});
  for (auto compose : {compose_half, compose_quadrant, compose_sextant, compose_braille}) {
    for (bool colour : {false, true}) {
      CellFrame frame;
      compose(empty, {nullptr, colour}, frame);
      for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
          EXPECT_EQ(frame.at(x, y), Cell{});
        }
      }
    }
  }
}

TEST(GlyphTables, EveryPatternHasItsOwnGlyphAndOnlyTheEmptyOneIsBlank) {
  const auto check = [](char32_t (*glyph)(unsigned), unsigned patterns) {
    std::set<char32_t> seen;
    for (unsigned pattern = 0; pattern < patterns; ++pattern) {
      EXPECT_TRUE(seen.insert(glyph(pattern)).second) << pattern;
      EXPECT_EQ(glyph(pattern) == U' ', pattern == 0) << pattern;
    }
  };
  check(half_glyph, 4);
  check(quadrant_glyph, 16);
  check(sextant_glyph, 64);
  check(braille_glyph, 256);
  // The code points themselves are checked against the Unicode names (glyph_names.py).
}

TEST(CellFrame, TextIsUtf8LinesOfItsCells) {
  CellFrame frame;
  frame.resize(3, 2);
  frame.at(0, 0).glyph = U'a';
  frame.at(1, 0).glyph = U'\u00e9';
  frame.at(2, 0).glyph = U'\u2588';
  frame.at(0, 1).glyph = U'\U0001FB00';
  EXPECT_EQ(frame.to_text(), "a\xc3\xa9\xe2\x96\x88\n\xf0\x9f\xac\x80  \n");
}

}  // namespace
}  // namespace donut
