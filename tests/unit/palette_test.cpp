// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "donut/palette.hpp"

namespace donut {
namespace {

TEST(Palette, LevelsSpreadTheShadesEvenlyDimmestFirst) {
  for (std::size_t levels : {1U, 3U, 4U, 11U, 13U}) {
    EXPECT_EQ(palette_level(0, levels), 0U);
    EXPECT_EQ(palette_level(255, levels), levels - 1);
    std::vector<int> per_level(levels);
    for (int shade = 0; shade < 256; ++shade) {
      const std::size_t level = palette_level(static_cast<std::uint8_t>(shade), levels);
      ASSERT_LT(level, levels);
      if (shade > 0) {
        EXPECT_GE(level, palette_level(static_cast<std::uint8_t>(shade - 1), levels));
      }
      ++per_level[level];
    }
    const auto [fewest, most] = std::minmax_element(per_level.begin(), per_level.end());
    EXPECT_LE(*most - *fewest, 1) << levels << " levels";
  }
  EXPECT_EQ(palette_level(200, 0), 0U);
}

TEST(Palette, XtermColoursAsRgb) {
  EXPECT_EQ(xterm_rgb(16), 0x000000);  // the cube's corners
  EXPECT_EQ(xterm_rgb(21), 0x0000FF);
  EXPECT_EQ(xterm_rgb(196), 0xFF0000);
  EXPECT_EQ(xterm_rgb(231), 0xFFFFFF);
  EXPECT_EQ(xterm_rgb(52), 0x5F0000);  // the first step is 95, then 40 a step
  EXPECT_EQ(xterm_rgb(110), 0x87AFD7);
  EXPECT_EQ(xterm_rgb(232), 0x080808);  // the gray ramp: 8 to 238 by 10
  EXPECT_EQ(xterm_rgb(255), 0xEEEEEE);
}

TEST(Palette, OffComesFirstAndEveryOtherHasBothColourSets) {
  const auto& palettes = colour_palettes();
  ASSERT_GE(palettes.size(), 2U);
  EXPECT_EQ(palettes[0].name, "off");
  EXPECT_TRUE(palettes[0].colours256.empty());
  for (std::size_t i = 1; i < palettes.size(); ++i) {
    EXPECT_EQ(find_palette(palettes[i].name), i);
    EXPECT_GE(palettes[i].colours256.size(), 2U) << palettes[i].name;
    EXPECT_GE(palettes[i].colours8.size(), 2U) << palettes[i].name;
    for (short colour : palettes[i].colours256) {
      EXPECT_TRUE(colour >= 16 && colour < 256) << "xterm's fixed colours, not the themeable 0-15";
    }
    for (const PaletteColour8& colour : palettes[i].colours8) {
      EXPECT_TRUE(colour.colour >= 0 && colour.colour < 8);
    }
  }
  EXPECT_EQ(find_palette("plaid"), palettes.size());
}

// The dimmest colour of each palette still shows on black, and the colours brighten in order:
// luma from xterm's RGB (Rec. 709 weights).
TEST(Palette, ColoursBrightenInOrderFromAVisibleStart) {
  const auto luma = [](int rgb) {
    return 0.2126 * (rgb >> 16 & 0xFF) + 0.7152 * (rgb >> 8 & 0xFF) + 0.0722 * (rgb & 0xFF);
  };
  for (std::size_t i = 1; i < colour_palettes().size(); ++i) {
    const ColourPalette& palette = colour_palettes()[i];
    double previous = 0.0;
    for (short colour : palette.colours256) {
      const double now = luma(xterm_rgb(colour));
      EXPECT_GT(now, previous) << palette.name << " colour " << colour;
      previous = now;
    }
    EXPECT_GE(luma(xterm_rgb(palette.colours256.front())), 25.0)
        << palette.name << ": its dimmest colour is too dark to see on black";
  }
}

// Luma of 0xRRGGBB (Rec. 709 weights).
double rgb_luma(int rgb) {
  return 0.2126 * (rgb >> 16 & 0xFF) + 0.7152 * (rgb >> 8 & 0xFF) + 0.0722 * (rgb & 0xFF);
}

// 24 bits look smoother than 256 colours: at least 32 levels against at least 16, each
// brightening in order and starting from a colour that shows on black.
TEST(Palette, EnoughLevelsAtEachDepthBrighteningInOrder) {
  for (std::size_t i = 1; i < colour_palettes().size(); ++i) {
    const ColourPalette& palette = colour_palettes()[i];
    const auto indexed = palette_colours(palette, ColourDepth::Indexed);
    const auto direct = palette_colours(palette, ColourDepth::Direct);
    EXPECT_GE(indexed.size(), 16U) << palette.name;
    EXPECT_EQ(direct.size(), kDirectLevels) << palette.name;
    EXPECT_GE(kDirectLevels, 32U);
    double previous = 0.0;
    for (const PaletteColour& colour : direct) {
      const double now = rgb_luma(colour.value);
      EXPECT_GT(now, previous) << palette.name;
      previous = now;
    }
    // The 24-bit palette runs through the 256-colour one: the same ends.
    EXPECT_EQ(direct.front().value, xterm_rgb(static_cast<short>(indexed.front().value)));
    EXPECT_EQ(direct.back().value, xterm_rgb(static_cast<short>(indexed.back().value)));
    EXPECT_EQ(palette_colours(palette, ColourDepth::Eight).size(), palette.colours8.size());
  }
}

TEST(Palette, FewerLevelsArePickedEvenlyFromDimmestToBrightest) {
  const auto ice = palette_colours(colour_palettes()[find_palette("ice")], ColourDepth::Direct);
  for (std::size_t most : {1U, 2U, 5U, 31U}) {
    const auto picked = evenly_picked(ice, most);
    ASSERT_EQ(picked.size(), most);
    EXPECT_EQ(picked.back().value, ice.back().value);
    if (most > 1) {
      EXPECT_EQ(picked.front().value, ice.front().value);
    }
    for (std::size_t k = 1; k < picked.size(); ++k) {
      EXPECT_GT(rgb_luma(picked[k].value), rgb_luma(picked[k - 1].value));
    }
  }
  EXPECT_EQ(evenly_picked(ice, 100).size(), ice.size());
}

TEST(Palette, SgrForEachDepth) {
  std::string out;
  append_sgr({3, Intensity::Bold}, ColourDepth::Eight, false, out);
  EXPECT_EQ(out, "33;1");
  out.clear();
  append_sgr({3, Intensity::Bold}, ColourDepth::Eight, true, out);
  EXPECT_EQ(out, "43") << "no intensity for a background";
  out.clear();
  append_sgr({208}, ColourDepth::Indexed, false, out);
  EXPECT_EQ(out, "38;5;208");
  out.clear();
  append_sgr({0xFF8700}, ColourDepth::Direct, true, out);
  EXPECT_EQ(out, "48;2;255;135;0");
}

TEST(Palette, DirectColourIsWhatTerminalsAnnounce) {
  EXPECT_TRUE(announces_direct_colour("truecolor"));
  EXPECT_TRUE(announces_direct_colour("24bit"));
  EXPECT_FALSE(announces_direct_colour(nullptr));
  EXPECT_FALSE(announces_direct_colour(""));
  EXPECT_FALSE(announces_direct_colour("yes"));
}

TEST(Palette, GreyIsGray) {
  EXPECT_EQ(find_palette("grey"), find_palette("gray"));
}

}  // namespace
}  // namespace donut
