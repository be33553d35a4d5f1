// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "donut/colour/palette.hpp"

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
      EXPECT_TRUE(palettes[i].terminal_colours ? colour >= 0 && colour < 16
                                               : colour >= 16 && colour < 256)
          << "xterm's fixed colours, not the themeable 0-15, unless the terminal's own";
    }
    for (const PaletteColour8& colour : palettes[i].colours8) {
      EXPECT_TRUE(colour.colour >= 0 && colour.colour < 8);
    }
  }
  EXPECT_EQ(find_palette("plaid"), palettes.size());
}

// The dimmest colour of each palette still shows on black (luma from xterm's RGB, Rec. 709
// weights), and the colours lighten in order (OKLab lightness).
TEST(Palette, ColoursLightenInOrderFromAVisibleStart) {
  const auto luma = [](int rgb) {
    return 0.2126 * (rgb >> 16 & 0xFF) + 0.7152 * (rgb >> 8 & 0xFF) + 0.0722 * (rgb & 0xFF);
  };
  for (std::size_t i = 1; i < colour_palettes().size(); ++i) {
    if (colour_palettes()[i].name == kCustomPalette || colour_palettes()[i].terminal_colours) {
      continue;  // one of the config file's, made by another test, or the terminal's own
    }
    const ColourPalette& palette = colour_palettes()[i];
    double previous = 0.0;
    for (short colour : palette.colours256) {
      const double now = oklab_of(xterm_rgb(colour)).lightness;
      EXPECT_GT(now, previous) << palette.name << " colour " << colour;
      previous = now;
    }
    EXPECT_GE(luma(xterm_rgb(palette.colours256.front())), 25.0)
        << palette.name << ": its dimmest colour is too dark to see on black";
    EXPECT_GE(luma(palette.colours24.front()), 25.0) << palette.name;
  }
}

TEST(OkLab, OttossonsReferenceValuesAndBack) {
  const OkLab white = oklab_of(0xFFFFFF);
  EXPECT_NEAR(white.lightness, 1.0, 1e-4);
  EXPECT_NEAR(white.a, 0.0, 1e-4);
  EXPECT_NEAR(white.b, 0.0, 1e-4);
  EXPECT_NEAR(oklab_of(0x000000).lightness, 0.0, 1e-9);
  const OkLab red = oklab_of(0xFF0000);  // sRGB red as Ottosson's post gives it
  EXPECT_NEAR(red.lightness, 0.627955, 1e-4);
  EXPECT_NEAR(red.a, 0.224863, 1e-4);
  EXPECT_NEAR(red.b, 0.125846, 1e-4);
  for (int rgb : {0x000000, 0xFFFFFF, 0xFF0000, 0x00FF00, 0x0000FF, 0x870000, 0x1060A0, 0x7F7F7F}) {
    EXPECT_EQ(rgb_of(oklab_of(rgb)), rgb) << std::hex << rgb;
  }
  EXPECT_NEAR(oklab_distance(white, oklab_of(0x000000)), 1.0, 1e-4);
}

// 24 bits look smoother than 256 colours: 32 levels against at least 10 (the colour cube is
// coarse, and only colours near the palette's path and lighter than the last are taken).
TEST(Palette, EnoughLevelsAtEachDepthLighteningInOrder) {
  for (std::size_t i = 1; i < colour_palettes().size(); ++i) {
    if (colour_palettes()[i].name == kCustomPalette || colour_palettes()[i].terminal_colours) {
      continue;  // one of the config file's, made by another test, or the terminal's own
    }
    const ColourPalette& palette = colour_palettes()[i];
    const auto indexed = palette_colours(palette, ColourDepth::Indexed);
    const auto direct = palette_colours(palette, ColourDepth::Direct);
    const auto eight = palette_colours(palette, ColourDepth::Eight);
    EXPECT_GE(indexed.size(), 10U) << palette.name;
    EXPECT_EQ(direct.size(), kDirectLevels) << palette.name;
    EXPECT_GE(kDirectLevels, 32U);
    EXPECT_GE(eight.size(), 3U) << palette.name;
    EXPECT_EQ(eight.size(), palette.colours8.size());
    const auto rising = [&](auto rgb_of_colour, const std::vector<PaletteColour>& colours,
                            const char* depth) {
      double previous = -1.0;
      for (const PaletteColour& colour : colours) {
        const double now = oklab_of(rgb_of_colour(colour)).lightness;
        EXPECT_GT(now, previous) << palette.name << " at " << depth;
        previous = now;
      }
    };
    rising([](const PaletteColour& c) { return c.value; }, direct, "24 bits");
    rising([](const PaletteColour& c) { return xterm_rgb(static_cast<short>(c.value)); }, indexed,
           "256 colours");
    rising(
        [](const PaletteColour& c) {
          return eight_colour_rgb({static_cast<short>(c.value), c.intensity});
        },
        eight, "8 colours");
    // The 256 colours follow the 24-bit ones from end to end.
    EXPECT_LT(oklab_distance(oklab_of(direct.front().value),
                             oklab_of(xterm_rgb(static_cast<short>(indexed.front().value)))),
              0.08)
        << palette.name;
    EXPECT_LT(oklab_distance(oklab_of(direct.back().value),
                             oklab_of(xterm_rgb(static_cast<short>(indexed.back().value)))),
              0.08)
        << palette.name;
  }
}

// The 24-bit palettes are smooth: every step between neighbours within a quarter of the mean
// step (perceptually equal, as far as 8 bits a channel allow), chroma changing by less than
// 0.025 a step (a sixth of a vivid colour's; the palest levels lose it fastest), and the hue
// turning one way only (where there is colour enough to have a hue).
TEST(Palette, TwentyFourBitStepsAreEqualAndHueAndChromaSmooth) {
  for (std::size_t i = 1; i < colour_palettes().size(); ++i) {
    if (colour_palettes()[i].name == kCustomPalette || colour_palettes()[i].terminal_colours) {
      continue;  // one of the config file's, made by another test, or the terminal's own
    }
    const ColourPalette& palette = colour_palettes()[i];
    std::vector<OkLab> colours;
    for (int rgb : palette.colours24) {
      colours.push_back(oklab_of(rgb));
    }
    ASSERT_EQ(colours.size(), kDirectLevels);
    double total = 0.0;
    for (std::size_t k = 1; k < colours.size(); ++k) {
      total += oklab_distance(colours[k - 1], colours[k]);
    }
    const double mean = total / static_cast<double>(colours.size() - 1);
    double turned = 0.0;
    for (std::size_t k = 1; k < colours.size(); ++k) {
      const double step = oklab_distance(colours[k - 1], colours[k]);
      EXPECT_GT(step, 0.75 * mean) << palette.name << " step " << k;
      EXPECT_LT(step, 1.25 * mean) << palette.name << " step " << k;
      EXPECT_LT(std::abs(chroma_of(colours[k]) - chroma_of(colours[k - 1])), 0.025)
          << palette.name << " step " << k;
      turned += std::remainder(hue_of(colours[k]) - hue_of(colours[k - 1]), 2.0 * std::numbers::pi);
    }
    constexpr double kHued = 0.04;     // chroma below this has no hue worth the name
    constexpr double kWobble = 0.035;  // 2 degrees: what rounding to 8 bits may do
    for (std::size_t k = 1; k < colours.size(); ++k) {
      if (chroma_of(colours[k]) < kHued || chroma_of(colours[k - 1]) < kHued) {
        continue;
      }
      const double turn =
          std::remainder(hue_of(colours[k]) - hue_of(colours[k - 1]), 2.0 * std::numbers::pi);
      EXPECT_GE(turned >= 0.0 ? turn : -turn, -kWobble) << palette.name << " step " << k;
    }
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
      EXPECT_GT(oklab_of(picked[k].value).lightness, oklab_of(picked[k - 1].value).lightness);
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

// The terminal's own colours follow its colour scheme: at every depth only colours 0-15 are
// sent (38;5;N at 256 colours and in place of 24-bit ones, 30-37 with bold at 8), dimmest first
// by xterm's default colours; its pictures take those defaults.
TEST(Palette, TheTerminalsOwnColoursAreItsSixteen) {
  const ColourPalette& terminal = colour_palettes().at(find_palette("ansi"));
  ASSERT_TRUE(terminal.terminal_colours);
  EXPECT_EQ(terminal.colours256.size(), 15U);
  EXPECT_EQ(shown_depth(terminal, ColourDepth::Direct), ColourDepth::Indexed);
  EXPECT_EQ(shown_depth(terminal, ColourDepth::Eight), ColourDepth::Eight);
  EXPECT_EQ(shown_depth(colour_palettes()[find_palette("fire")], ColourDepth::Direct),
            ColourDepth::Direct);
  double previous = -1.0;
  for (std::size_t k = 0; k < terminal.colours256.size(); ++k) {
    const short index = terminal.colours256[k];
    EXPECT_TRUE(index >= 1 && index < 16) << index;
    const PaletteColour8 eight = terminal.colours8.at(k);
    EXPECT_EQ(eight.colour + (eight.intensity == Intensity::Bold ? 8 : 0), index);
    EXPECT_EQ(terminal.colours24.at(k), eight_colour_rgb(eight));
    const double lightness = oklab_of(terminal.colours24[k]).lightness;
    EXPECT_GT(lightness, previous) << index;
    previous = lightness;
  }
  EXPECT_EQ(terminal.colours256.back(), 15) << "bright white the brightest";
  for (ColourDepth depth : {ColourDepth::Indexed, ColourDepth::Direct, ColourDepth::Eight}) {
    const ColourDepth shown = shown_depth(terminal, depth);
    for (const PaletteColour& colour : palette_colours(terminal, shown)) {
      std::string sgr;
      append_sgr(colour, shown, false, sgr);
      const bool eight = sgr.size() >= 2 && sgr[0] == '3' && sgr[1] >= '0' && sgr[1] <= '7' &&
                         (sgr.size() == 2 || sgr.substr(2) == ";1");
      const bool indexed = sgr.rfind("38;5;", 0) == 0 && std::stoi(sgr.substr(5)) < 16;
      EXPECT_TRUE(shown == ColourDepth::Eight ? eight : indexed) << sgr;
    }
  }
}

// 8-colour terminals are often white (xterm -rv, -bg white): there white and bold white vanish,
// so no hued palette's 8 colours light up to them; it ends in the bright colour of its top's hue
// instead (fire and amber in bold yellow, ice in bold cyan), and takes no colour of a hue far
// from its own (fire no cyan). Gray has only the whites.
TEST(Palette, EightColoursNeverLightUpToWhite) {
  for (std::size_t i = 1; i < colour_palettes().size(); ++i) {
    const ColourPalette& palette = colour_palettes()[i];
    if (palette.name == kCustomPalette || palette.terminal_colours || palette.name == "gray") {
      continue;
    }
    for (const PaletteColour8& colour : palette.colours8) {
      EXPECT_TRUE(colour.colour != 7 || colour.intensity == Intensity::Dim)
          << palette.name << ": white would vanish on a white terminal";
    }
    EXPECT_EQ(palette.colours8.back().intensity, Intensity::Bold) << palette.name;
  }
  const auto top = [](const char* name) {
    return colour_palettes()[find_palette(name)].colours8.back();
  };
  EXPECT_EQ(top("fire").colour, 3);
  EXPECT_EQ(top("amber").colour, 3);
  EXPECT_EQ(top("ice").colour, 6);
  for (const PaletteColour8& colour : colour_palettes()[find_palette("fire")].colours8) {
    EXPECT_NE(colour.colour, 6) << "no cyan in fire";
  }
  for (const PaletteColour8& colour : colour_palettes()[find_palette("gray")].colours8) {
    EXPECT_EQ(colour.colour, 7);
  }
}

TEST(Palette, GreyIsGray) {
  EXPECT_EQ(find_palette("grey"), find_palette("gray"));
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// Amber (a monitor's phosphor, one hue) and fire (red through orange to yellow) look apart all
// the way up, not only at their ends: their quarter, middle and three-quarter colours differ by
// several just-noticeable steps (OKLab deltaE about 0.02 each).
TEST(Palette, AmberAndFireLookApartInTheirMiddleTones) {
  const ColourPalette& amber = colour_palettes()[find_palette("amber")];
  const ColourPalette& fire = colour_palettes()[find_palette("fire")];
  for (std::size_t level : {kDirectLevels / 4, kDirectLevels / 2, kDirectLevels * 3 / 4}) {
    EXPECT_GT(oklab_distance(oklab_of(amber.colours24[level]), oklab_of(fire.colours24[level])),
              0.07)
        << "level " << level;
  }
}

}  // namespace
}  // namespace donut
