#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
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

// The view gives every colour of every palette its own colour pair, and a chtype holds pair
// numbers up to 255.
TEST(Palette, EveryColourFitsInAChtypeColourPair) {
  std::size_t pairs = 0;
  for (const ColourPalette& palette : colour_palettes()) {
    pairs += std::max(palette.colours256.size(), palette.colours8.size());
  }
  EXPECT_LT(pairs, 256U);
}

TEST(Palette, GreyIsGray) {
  EXPECT_EQ(find_palette("grey"), find_palette("gray"));
}

}  // namespace
}  // namespace donut
