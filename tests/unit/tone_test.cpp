// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/colour/tone.hpp"
#include "donut/frame/composers.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/scene/model.hpp"

namespace donut {
namespace {

// CIE L* (0 to 100) of a colour, from its relative luminance.
double cie_lightness(int rgb) {
  const auto linear = [](int channel) {
    const double encoded = channel / 255.0;
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126 * linear(rgb >> 16 & 0xFF) + 0.7152 * linear(rgb >> 8 & 0xFF) +
                   0.0722 * linear(rgb & 0xFF);
  return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : y * 24389.0 / 27.0;
}

TEST(Tone, RisesFromBlackAndOnlyAHighlightReachesTheTop) {
  EXPECT_EQ(perceived_shade(0.0F), 0);
  EXPECT_EQ(perceived_shade(-0.4F), 0);
  EXPECT_EQ(perceived_shade(std::nanf("")), 0);
  EXPECT_EQ(perceived_shade(kBrightest), 255);
  EXPECT_EQ(perceived_shade(9.0F), 255);
  EXPECT_LT(perceived_shade(1.0F), 240);  // diffuse light alone
  int previous = -1;
  for (int step = 0; step <= 4000; ++step) {
    const int shade = perceived_shade(static_cast<float>(step) / 2000.0F);
    ASSERT_GE(shade, previous) << step;
    EXPECT_LE(shade - previous, step < 40 ? 255 : 6) << "no jumps: " << step;
    previous = shade;
  }
  for (double luminance : {0.0, 0.01, 0.2, 0.5, 0.9, 1.0}) {
    const auto code = static_cast<std::uint16_t>(std::lround(luminance * kLuminanceCodeTop));
    EXPECT_NEAR(shade_of_luminance(code), 255.0 * lightness_of_luminance(luminance), 1.0);
  }
}

// The palette lookup is on linear light: a gray palette from black to white shows luminance 0.5
// at L* 76, a quarter at L* 58, not at 50 and 25.
TEST(Tone, APaletteShowsLinearHalfAtLStar76) {
  const ColourPalette gray = custom_palette("test", {0x000000, 0xFFFFFF});
  const auto colour_at = [&](double luminance) {
    const auto code = static_cast<std::uint16_t>(std::lround(luminance * kLuminanceCodeTop));
    return gray.colours24[palette_level(shade_of_luminance(code), gray.colours24.size())];
  };
  EXPECT_NEAR(cie_lightness(colour_at(1.0)), 100.0, 0.5);
  EXPECT_NEAR(cie_lightness(colour_at(0.5)), 76.0, 2.5);
  EXPECT_NEAR(cie_lightness(colour_at(0.25)), 58.0, 2.5);
  EXPECT_LT(cie_lightness(colour_at(0.0)), 1.0);
}

// A cell half lit at intensity 1 and half unlit shows the mean of their luminances, not the
// mean of their perceived shades.
TEST(Tone, ACellsPixelsAverageAsLight) {
  Raster raster({1, 2, 1.0});
  raster.plot(raster.index(0, 0), 1.0F, 1.0F);
  raster.plot(raster.index(0, 1), 1.0F, 0.0F);
  CellFrame frame;
  compose_half(raster, {.colour = true, .backgrounds = false}, frame);
  const auto mean = static_cast<std::uint16_t>((luminance_code(1.0F) + 1) / 2);
  EXPECT_EQ(frame.at(0, 0).foreground, shade_of_luminance(mean));
  EXPECT_GT(frame.at(0, 0).foreground, perceived_shade(1.0F) / 2 + 30);
  // An uncovered pixel is no light at all: a half-covered cell is its covered pixel's shade.
  Raster half({1, 2, 1.0});
  half.plot(half.index(0, 0), 1.0F, 0.25F);
  compose_half(half, {.colour = true, .backgrounds = false}, frame);
  EXPECT_EQ(frame.at(0, 0).foreground, perceived_shade(0.25F));
}

// In the monochrome block modes the dither draws a share of the pixels that follows their
// perceived lightness, not their intensity.
TEST(Tone, TheMonochromeDitherFollowsPerceivedLightness) {
  constexpr int kSide = 16;
  for (float intensity : {0.25F, 0.6F, 0.9F}) {
    Raster raster({kSide, kSide, 1.0});
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        raster.plot(raster.index(x, y), 1.0F, intensity);
      }
    }
    CellFrame frame;
    compose_quadrant(raster, {}, frame);
    int drawn = 0;
    for (int y = 0; y < frame.height(); ++y) {
      for (int x = 0; x < frame.width(); ++x) {
        for (unsigned pattern = 0; pattern < 16; ++pattern) {
          drawn += quadrant_glyph(pattern) == frame.at(x, y).glyph ? std::popcount(pattern) : 0;
        }
      }
    }
    const double share = drawn / static_cast<double>(kSide * kSide);
    EXPECT_NEAR(share, perceived_shade(intensity) / 255.0, 0.07) << intensity;
  }
  EXPECT_GT(std::abs(perceived_shade(0.6F) / 255.0 - 0.6), 0.08);
}

// The default look (front light, no highlight) keeps its brightest part graded: no colour holds
// a fifth of the donut's pixels (the linear lookup put 36 % in one, a screenshot review 25 to
// 39 %), and almost none reach the palette's top colour.
TEST(Tone, TheDefaultLightDoesNotBlowTheBrightestPartToOneColour) {
  DonutState start;
  start.mode = RenderMode::Half;
  Model model(start, {100, 30, 2.0});
  FrameRenderer renderer;
  std::size_t pixels = 0;
  std::size_t at_top = 0;
  for (int frame = 0; frame < 60; ++frame) {
    const Raster& raster = renderer.rasterize(model);
    std::vector<std::size_t> per_level(kDirectLevels);
    std::size_t covered = 0;
    for (int y = 0; y < raster.height(); ++y) {
      for (int x = 0; x < raster.width(); ++x) {
        if (raster.covered(x, y)) {
          ++per_level[palette_level(perceived_shade(raster.illumination(x, y)), kDirectLevels)];
          ++covered;
        }
      }
    }
    const std::size_t most = *std::max_element(per_level.begin(), per_level.end());
    EXPECT_LT(static_cast<double>(most) / static_cast<double>(covered), 0.2) << "frame " << frame;
    pixels += covered;
    at_top += per_level.back();
    for (int step = 0; step < 5; ++step) {
      model.step();
    }
  }
  EXPECT_LT(static_cast<double>(at_top) / static_cast<double>(pixels), 0.02);
}

}  // namespace
}  // namespace donut
