// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include "donut/colour/tone.hpp"
#include "donut/frame/composers.hpp"
#include "donut/frame/mode_drawing.hpp"
#include "donut/frame/picture.hpp"

namespace donut {
namespace {

// The intensity that a pixel shows at `shade` (perceived_shade() undone, by bisection).
float intensity_of(int shade) {
  float below = 0.0F;
  float above = kBrightest;
  for (int step = 0; step < 40; ++step) {
    const float middle = (below + above) / 2.0F;
    (perceived_shade(middle) < shade ? below : above) = middle;
  }
  return above;
}

// What pixels of these shades show together: their luminances' mean, as a shade.
std::int16_t mixed(std::initializer_list<int> shades) {
  int sum = 0;
  for (int shade : shades) {
    sum += luminance_code(intensity_of(shade));
  }
  const int count = static_cast<int>(shades.size());
  return shade_of_luminance(static_cast<std::uint16_t>((sum + count / 2) / count));
}

// A raster of `width` x `height` pixels; `shade` says each pixel's shade (0 to 255) or -1 for no
// surface.
template <typename Shade>
Raster raster_of(int width, int height, Shade shade) {
  Raster raster({width, height, 1.0});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int value = shade(x, y);
      if (value >= 0) {
        raster.plot(raster.index(x, y), 1.0F, intensity_of(value));
      }
    }
  }
  return raster;
}

TEST(ShadeOf, EveryShadeTheTestsUseIsOnePixelsShade) {
  for (int shade :
       {0, 10, 20, 30, 40, 90, 100, 102, 110, 111, 120, 130, 140, 180, 200, 220, 250, 255}) {
    EXPECT_EQ(perceived_shade(intensity_of(shade)), shade);
  }
}

TEST(Dither, KeepsTheMeanBrightnessAndEvenAnUnlitSurfaceShows) {
  double previous = 0.0;
  for (int shade = 0; shade < 256; ++shade) {
    int on = 0;
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        on += dithered_on(x + 3, y + 5, static_cast<std::uint8_t>(shade)) ? 1 : 0;
      }
    }
    const double fraction = on / 4096.0;
    // One pixel in sixteen at 0, all at 255, evenly between.
    const double wanted = (1.0 + 15.0 * shade / 255.0) / 16.0;
    EXPECT_NEAR(fraction, wanted, 1.0 / 256.0) << "shade " << shade;
    EXPECT_GE(fraction, previous) << "shade " << shade;
    previous = fraction;
  }
}

TEST(Dither, APixelDrawnAtAShadeIsDrawnAtEveryBrighterOne) {
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      for (int shade = 1; shade < 256; ++shade) {
        if (dithered_on(x, y, static_cast<std::uint8_t>(shade - 1))) {
          ASSERT_TRUE(dithered_on(x, y, static_cast<std::uint8_t>(shade))) << x << "," << y;
        }
      }
    }
  }
}

TEST(Dither, TheGrainIsFixedToTheScreen) {
  // Two frames of one flat shade whose surfaces lie apart (a donut that turned): a cell covered
  // whole in both, and the pixels above it too (the block modes' seams depend on them), draws the
  // same pixels in both, as each pixel's threshold is its own.
  const auto disc = [](int cx, int cy) {
    return [cx, cy](int x, int y) {
      return (x - cx) * (x - cx) + (y - cy) * (y - cy) < 26 * 26 ? 100 : -1;
    };
  };
  const auto one = disc(34, 30);
  const auto other = disc(46, 40);
  struct Case {
    Composer compose;
    int wide;
    int tall;
  };
  for (const Case& mode : {Case{compose_half, 1, 2}, Case{compose_quadrant, 2, 2},
                           Case{compose_sextant, 2, 3}, Case{compose_braille, 2, 4}}) {
    CellFrame first;
    CellFrame second;
    mode.compose(raster_of(80, 72, one), {}, first);
    mode.compose(raster_of(80, 72, other), {}, second);
    int compared = 0;
    for (int y = 0; y < first.height(); ++y) {
      for (int x = 0; x < first.width(); ++x) {
        bool whole = true;
        for (int r = -1; r < mode.tall; ++r) {
          for (int c = 0; c < mode.wide; ++c) {
            const int px = x * mode.wide + c;
            const int py = y * mode.tall + r;
            whole = whole && one(px, py) >= 0 && other(px, py) >= 0;
          }
        }
        if (whole) {
          EXPECT_EQ(first.at(x, y).glyph, second.at(x, y).glyph) << x << "," << y;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 50);
  }
}

TEST(HalfBlocks, ColourIsExactTheUpperPixelAndTheLowerOne) {
  // The upper pixel is always the background where it is covered (a font's block glyphs may
  // leave the cell's top row out), the lower one the lower half block's colour.
  const CompositionStyle colour{nullptr, true};
  for (int upper : {-1, 0, 40, 200, 255}) {
    for (int lower : {-1, 0, 40, 200, 255}) {
      CellFrame frame;
      compose_half(raster_of(1, 2, [&](int, int y) { return y == 0 ? upper : lower; }), colour,
                   frame);
      ASSERT_EQ(frame.width(), 1);
      ASSERT_EQ(frame.height(), 1);
      const Cell cell = frame.at(0, 0);
      const auto up = static_cast<std::int16_t>(upper);
      const auto low = static_cast<std::int16_t>(lower);
      if (upper < 0 && lower < 0) {
        EXPECT_EQ(cell, Cell{});
      } else if (lower < 0) {
        EXPECT_EQ(cell, (Cell{U'\u2580', up, kNoShade}));
      } else if (upper < 0) {
        EXPECT_EQ(cell, (Cell{U'\u2584', low, kNoShade}));
      } else if (upper == lower) {
        EXPECT_EQ(cell, (Cell{U' ', kNoShade, up}));
      } else {
        EXPECT_EQ(cell, (Cell{U'\u2584', low, up}));
      }
    }
  }
}

TEST(HalfBlocks, AnUpperPixelBelowTheSurfaceIsTheBackgroundOfAnEmptyLowerHalf) {
  // Two cells, one above the other: the lower cell's upper pixel is covered, its lower one not.
  // Its top pixel row, which a font's half block may leave out, must not show the terminal's
  // background between two covered pixels: the lower half is the glyph, in that background.
  CellFrame frame;
  compose_half(raster_of(1, 4, [](int, int y) { return y < 3 ? 100 + 40 * y : -1; }),
               {nullptr, true}, frame);
  ASSERT_EQ(frame.height(), 2);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2584', 140, 100}));
  EXPECT_EQ(frame.at(0, 1), (Cell{U'\u2584', kNoShade, 180}));
  // Nothing above: the plain way, the upper half block in its colour.
  compose_half(raster_of(1, 4, [](int, int y) { return y == 2 ? 102 : -1; }), {nullptr, true},
               frame);
  EXPECT_EQ(frame.at(0, 1), (Cell{U'\u2580', 102, kNoShade}));
}

// The pixels a 2x2 cell's glyph draws.
unsigned quadrant_pattern(const Cell& cell) {
  unsigned pattern = 0;
  while (pattern < 16 && quadrant_glyph(pattern) != cell.glyph) {
    ++pattern;
  }
  return pattern;
}

// The shade each pixel of a 2x2 cell shows: the glyph's pixels its foreground, the others its
// background; -1 for the terminal's own background.
std::array<int, 4> quadrant_pixels(const Cell& cell) {
  const unsigned pattern = quadrant_pattern(cell);
  std::array<int, 4> shown{};
  for (unsigned bit = 0; bit < 4; ++bit) {
    shown[bit] = (pattern >> bit & 1U) != 0 ? cell.foreground : cell.background;
  }
  return shown;
}

TEST(Blocks, InColourTheBackgroundHoldsTheTopRowAndThePictureIsTheSame) {
  // Every pattern of four shades out of three (and none): each pixel shows its group's mean,
  // the groups the brighter pixels and the rest as before; and in a cell covered whole the top
  // row's brighter pixel is never the glyph's, so a font whose blocks leave the top row out
  // still shows it right.
  const std::array<int, 4> values = {-1, 20, 130, 250};
  for (int code = 0; code < 256; ++code) {
    std::array<int, 4> shades{};
    for (int bit = 0; bit < 4; ++bit) {
      shades[static_cast<std::size_t>(bit)] =
          values[static_cast<std::size_t>(code >> (2 * bit) & 3)];
    }
    CellFrame frame;
    compose_quadrant(
        raster_of(2, 2, [&](int x, int y) { return shades[static_cast<std::size_t>(y * 2 + x)]; }),
        {nullptr, true}, frame);
    const Cell cell = frame.at(0, 0);
    const std::array<int, 4> shown = quadrant_pixels(cell);
    int covered = 0;
    std::vector<int> lit;
    for (int shade : shades) {
      covered += shade >= 0 ? 1 : 0;
      if (shade >= 0) {
        lit.push_back(shade);
      }
    }
    const auto mix = [](const std::vector<int>& group) -> int {
      switch (group.size()) {
        case 1: return mixed({group[0]});
        case 2: return mixed({group[0], group[1]});
        case 3: return mixed({group[0], group[1], group[2]});
        default: return mixed({group[0], group[1], group[2], group[3]});
      }
    };
    for (std::size_t bit = 0; bit < 4; ++bit) {
      EXPECT_EQ(shown[bit] < 0, shades[bit] < 0) << code << " pixel " << bit;
      if (covered < 4 && shades[bit] >= 0) {
        EXPECT_EQ(shown[bit], mix(lit)) << code << " pixel " << bit;
      }
      if (covered == 4) {
        // Brighter than the mean or not: the same group, shown in that group's mean.
        const int mean = mix(lit);
        std::vector<int> group;
        for (int other : shades) {
          if ((other > mean) == (shades[bit] > mean)) {
            group.push_back(other);
          }
        }
        EXPECT_EQ(shown[bit], mix(group)) << code << " pixel " << bit;
      }
    }
    if (covered == 4) {
      // The top row's brighter pixel is the background's, and both are when they match.
      const unsigned pattern = quadrant_pattern(cell);
      const unsigned brighter = shades[1] > shades[0] ? 1U : 0U;
      EXPECT_EQ(pattern >> brighter & 1U, 0U) << code;
      if (shown[0] == shown[1]) {
        EXPECT_EQ(pattern & 3U, 0U) << code;
      }
      EXPECT_NE(cell.background, kNoShade) << code;
    }
  }
}

TEST(Blocks, AWholeCellSplitsIntoItsBrighterPixelsAndTheRestEachInItsMean) {
  // Quadrants 10, 30 on top, 200, 220 below: the lower half is the glyph.
  const int shades[2][2] = {{10, 30}, {200, 220}};
  CellFrame frame;
  compose_quadrant(raster_of(2, 2, [&](int x, int y) { return shades[y][x]; }), {nullptr, true},
                   frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2584', mixed({200, 220}), mixed({10, 30})}));
  // Without background colours (an 8-colour terminal) the cell is whole, in the mean of all.
  compose_quadrant(raster_of(2, 2, [&](int x, int y) { return shades[y][x]; }),
                   {nullptr, true, false}, frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2588', mixed({10, 30, 200, 220}), kNoShade}));
  // A cell partly covered draws its covered pixels in their mean; the rest is the terminal's.
  const int partial[3][2] = {{-1, 90}, {-1, 100}, {-1, 111}};
  compose_sextant(raster_of(2, 3, [&](int x, int y) { return partial[y][x]; }), {nullptr, true},
                  frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2590', mixed({90, 100, 111}), kNoShade}));
}

TEST(Braille, InColourEveryCoveredDotIsDrawnLiftedAndAWholeCellOnABackground) {
  // The dots cover a fifth of the cell: they are lifted halfway from the mean shade to white,
  // and a cell covered whole has a background of 95% of its mean, so that it reads as bright as
  // a half-block cell (tests/screenshot/brightness_check.py measures it).
  CellFrame frame;
  compose_braille(raster_of(2, 4, [](int x, int y) { return x == 0 ? 100 + 10 * y : -1; }),
                  {nullptr, true}, frame);
  // Dots 1, 2, 3 and 7: the left column, lifted halfway from their mean to white.
  const auto lifted = [](std::int16_t mean) {
    return static_cast<std::int16_t>(mean + (255 - mean) * 50 / 100);
  };
  // Covered in half, on the whole cell's background times a quarter (the half squared).
  const std::int16_t left = mixed({100, 110, 120, 130});
  EXPECT_EQ(frame.at(0, 0),
            (Cell{U'\u2847', lifted(left), static_cast<std::int16_t>(left * 95 / 100 / 4)}));
  compose_braille(raster_of(2, 4, [](int, int) { return 100; }), {nullptr, true}, frame);
  const std::int16_t whole = mixed({100});
  EXPECT_EQ(frame.at(0, 0),
            (Cell{U'\u28FF', lifted(whole), static_cast<std::int16_t>(whole * 95 / 100)}));
  // Without background colours (8-colour terminals): the dots in the mean shade.
  compose_braille(raster_of(2, 4, [](int, int) { return 100; }), {nullptr, true, false}, frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u28FF', whole, kNoShade}));
}

TEST(Braille, InColourAnEdgeCellFadesInAsTheSurfaceCoversItPixelByPixel) {
  // As the outline crosses a cell, the cell gains its pixels one by one: its dots are the covered
  // pixels and nothing else, and its background brightens step by step to a whole cell's, never
  // by much at once (before, it stayed black until the last pixel and then jumped to all of it,
  // so the outline flickered between dots on black and lit cells as the donut turned).
  const std::array<int, 8> order = {7, 6, 5, 3, 4, 1, 2, 0};  // bits, from the bottom right
  CellFrame frame;
  int previous = 0;
  unsigned covered = 0;
  for (const int bit : order) {
    covered |= 1U << static_cast<unsigned>(bit);
    compose_braille(raster_of(2, 4,
                              [covered](int x, int y) {
                                return (covered >> static_cast<unsigned>(y * 2 + x) & 1U) != 0 ? 150
                                                                                               : -1;
                              }),
                    {nullptr, true}, frame);
    const Cell& cell = frame.at(0, 0);
    EXPECT_EQ(pixels_drawn(cell.glyph, RenderMode::Braille), covered);
    const int background = std::max<int>(cell.background, 0);  // kNoShade: the terminal's black
    ASSERT_GE(background, previous) << std::popcount(covered) << " pixels";
    EXPECT_LE(background - previous, mixed({150}) / 4) << std::popcount(covered) << " pixels";
    previous = background;
  }
  EXPECT_EQ(previous, mixed({150}) * 95 / 100);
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
  compose_braille(raster_of(64, 64, [](int, int) { return 0; }), {nullptr, false}, frame);
  int dots = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 32; ++x) {
      const char32_t glyph = frame.at(x, y).glyph;
      dots += glyph == U' ' ? 0 : __builtin_popcount(glyph - U'\u2800');
    }
  }
  EXPECT_EQ(dots, 64 * 64 / 16);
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

TEST(GlyphTables, AReversedBlockDrawsTheOtherPixels) {
  for (unsigned pattern = 0; pattern < 4; ++pattern) {
    EXPECT_EQ(reversed_block(half_glyph(pattern)), half_glyph(3U & ~pattern)) << pattern;
  }
  for (unsigned pattern = 0; pattern < 16; ++pattern) {
    EXPECT_EQ(reversed_block(quadrant_glyph(pattern)), quadrant_glyph(15U & ~pattern)) << pattern;
  }
  for (unsigned pattern = 0; pattern < 64; ++pattern) {
    EXPECT_EQ(reversed_block(sextant_glyph(pattern)), sextant_glyph(63U & ~pattern)) << pattern;
  }
  EXPECT_EQ(reversed_block(U'#'), U'#');
  EXPECT_EQ(reversed_block(braille_glyph(255)), braille_glyph(255));
}

TEST(Blocks, WithoutColourACellUnderDrawnPixelsIsReversedSoItsTopRowShowsNoSeam) {
  // A bright surface draws every pixel. The font's block glyph leaves the top pixel row out: a
  // dark line between the drawn pixels above and below. Reversed, that row is drawn; but not in
  // the surface's top cells, where the row above is empty, nor in braille, whose dots leave gaps.
  struct Case {
    Composer compose;
    int tall;
  };
  for (const Case& mode :
       {Case{compose_half, 2}, Case{compose_quadrant, 2}, Case{compose_sextant, 3}}) {
    const auto bright = [&mode](int, int y) { return y >= mode.tall ? 255 : -1; };
    CellFrame frame;
    mode.compose(raster_of(8, 4 * mode.tall, bright), {}, frame);
    for (int x = 0; x < frame.width(); ++x) {
      EXPECT_EQ(frame.at(x, 1).background, kNoShade) << x;
      for (int y = 2; y < frame.height(); ++y) {
        EXPECT_EQ(frame.at(x, y), (Cell{U'\u2588', kNoShade, kReversed})) << x << "," << y;
      }
    }
    // The text of the frame (--dump) keeps the glyphs.
    std::string full_row;
    for (int x = 0; x < frame.width(); ++x) {
      full_row += "\u2588";
    }
    const std::string text = frame.to_text();
    EXPECT_EQ(text.substr(text.size() - full_row.size() - 1), full_row + "\n");
  }
  CellFrame frame;
  compose_braille(raster_of(8, 16, [](int, int y) { return y >= 4 ? 255 : -1; }), {}, frame);
  EXPECT_EQ(frame.at(1, 2), (Cell{U'\u28FF', kNoShade, kNoShade}));
  // In half blocks a cell is reversed exactly when its upper pixel is drawn below a drawn one.
  compose_half(raster_of(1, 6, [](int, int y) { return y == 0 || y == 3 ? -1 : 255; }), {}, frame);
  EXPECT_EQ(frame.at(0, 0), (Cell{U'\u2584', kNoShade, kNoShade}));
  EXPECT_EQ(frame.at(0, 1), (Cell{U'\u2580', kNoShade, kReversed}));
  EXPECT_EQ(frame.at(0, 2), (Cell{U'\u2588', kNoShade, kNoShade})) << "nothing drawn above";
}

TEST(Blocks, WithoutColourNoCellInsideTheSurfaceShowsAWrongTopLine) {
  // The top pixel row a font leaves out shows the cell's background: the terminal's (plain) or
  // the drawn pixels' colour (reversed). It is wrong over a drawn pixel below a drawn one when
  // plain, over an undrawn one below an undrawn one when reversed. Where the dither puts a drawn
  // pair beside an undrawn pair in a two-pixel top row, one of them was wrong whichever way: the
  // cell's top pixels trade places instead. Inside a flat surface of any mid shade, none is.
  struct Case {
    Composer compose;
    RenderMode mode;
    int wide, tall;
  };
  for (const Case& mode : {Case{compose_quadrant, RenderMode::Quadrant, 2, 2},
                           Case{compose_sextant, RenderMode::Sextant, 2, 3}}) {
    for (int shade : {40, 90, 120, 180, 220}) {
      CellFrame frame;
      mode.compose(raster_of(80, 24 * mode.tall, [shade](int, int) { return shade; }), {}, frame);
      const unsigned top_row = (1U << static_cast<unsigned>(mode.wide)) - 1;
      const unsigned bottom_shift = static_cast<unsigned>(mode.wide * (mode.tall - 1));
      int wrong = 0;
      for (int y = 1; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
          const Cell& cell = frame.at(x, y);
          const unsigned top = pixels_drawn(cell.glyph, mode.mode) & top_row;
          const unsigned above = pixels_drawn(frame.at(x, y - 1).glyph, mode.mode) >> bottom_shift;
          wrong +=
              std::popcount(cell.background == kReversed ? top_row & ~top & ~above : top & above);
        }
      }
      EXPECT_EQ(wrong, 0) << mode_spec(mode.mode).name << " shade " << shade;
    }
  }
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
