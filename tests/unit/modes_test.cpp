// SPDX-License-Identifier: MIT
// The text mode's picture properties, at pixel level, for every sub-cell mode: the raster is the
// cells times the mode's pixels, the donut round on screen, filling it, one empty cell kept on
// every side, no holes against ray casting, no drift.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>

#include "donut/frame/frame_renderer.hpp"
#include "donut/frame/mode_drawing.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/render_mode.hpp"
#include "render_checks.hpp"

namespace donut {
namespace {

using namespace testing;  // NOLINT: the shared checks

// The first mode of the table called `name`: each name must find its own row.
std::optional<RenderMode> find_mode(std::string_view name) {
  for (const ModeSpec& spec : render_modes()) {
    if (spec.name == name) {
      return spec.mode;
    }
  }
  return std::nullopt;
}

constexpr std::array kSubCellModes = {RenderMode::Half, RenderMode::Quadrant, RenderMode::Sextant,
                                      RenderMode::Braille};

std::string name_of(RenderMode mode) {
  return std::string(mode_spec(mode).name);
}

Picture draw_cells(RenderMode mode, CellGrid cells, Projection projection,
                   const EulerAngles& angles, double major_radius = 2.0) {
  return draw(major_radius, projection, pixel_grid(cells, mode), angles, kLightFromViewer,
              mode_spec(mode).max_samples);
}

TEST(ModeTable, RowsAreInTheEnumsOrderWithTheirPixelsPerCell) {
  const auto& modes = render_modes();
  for (std::size_t i = 0; i < modes.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(modes[i].mode), i);
    EXPECT_EQ(find_mode(modes[i].name), modes[i].mode);
    EXPECT_EQ(modes[i].needs_unicode, modes[i].mode != RenderMode::Text);
  }
  const auto pixels = [](RenderMode mode) {
    return std::pair{mode_spec(mode).pixels_wide, mode_spec(mode).pixels_tall};
  };
  EXPECT_EQ(pixels(RenderMode::Text), std::pair(1, 1));
  EXPECT_EQ(pixels(RenderMode::Half), std::pair(1, 2));
  EXPECT_EQ(pixels(RenderMode::Quadrant), std::pair(2, 2));
  EXPECT_EQ(pixels(RenderMode::Sextant), std::pair(2, 3));
  EXPECT_EQ(pixels(RenderMode::Braille), std::pair(2, 4));
  EXPECT_EQ(find_mode("blocks"), std::nullopt);
}

// The fallback chain, as the mode table writes it: braille, sextant, quadrant, half, text.
TEST(ModeTable, AModeTheTerminalCannotShowFallsBackAlongItsChain) {
  for (const ModeSpec& spec : render_modes()) {
    EXPECT_EQ(showable_mode(spec.mode, kAllGlyphs), spec.mode) << spec.name;  // all shown
    EXPECT_EQ(showable_mode(spec.mode, 0), RenderMode::Text) << spec.name;    // ASCII alone
  }
  const unsigned no_sextants = kAllGlyphs & ~kGlyphsSextants;
  EXPECT_EQ(showable_mode(RenderMode::Sextant, no_sextants), RenderMode::Quadrant);
  EXPECT_EQ(showable_mode(RenderMode::Braille, no_sextants), RenderMode::Braille);
  const unsigned blocks_only = kGlyphsUnicode;
  EXPECT_EQ(showable_mode(RenderMode::Braille, blocks_only), RenderMode::Quadrant);
  EXPECT_EQ(showable_mode(RenderMode::Sextant, blocks_only), RenderMode::Quadrant);
  EXPECT_EQ(showable_mode(RenderMode::Half, blocks_only), RenderMode::Half);
  EXPECT_EQ(showable_mode(RenderMode::Braille, kGlyphsUnicode | kGlyphsSextants),
            RenderMode::Sextant);
  // Each step of a chain has no more pixels a cell than the mode it falls back from.
  for (const ModeSpec& spec : render_modes()) {
    const ModeSpec& next = mode_spec(spec.fallback);
    EXPECT_LE(next.pixels_wide * next.pixels_tall, spec.pixels_wide * spec.pixels_tall)
        << spec.name;
  }
}

// Stepping with the m key skips what the terminal cannot show, as the chain does.
TEST(ModeTable, StepsSkipTheModesThatNeedUnicodeWithoutIt) {
  EXPECT_EQ(next_mode(RenderMode::Text, 1, true), RenderMode::Half);
  EXPECT_EQ(next_mode(RenderMode::Text, 1, false), RenderMode::Text);
  EXPECT_EQ(next_mode(RenderMode::Text, -1, true), RenderMode::Braille);
}

TEST(ModeTable, CyclingSkipsTheUnicodeModesWithoutUnicode) {
  EXPECT_EQ(next_mode(RenderMode::Text, 1, true), RenderMode::Half);
  EXPECT_EQ(next_mode(RenderMode::Braille, 1, true), RenderMode::Text);
  EXPECT_EQ(next_mode(RenderMode::Text, -1, true), RenderMode::Braille);
  EXPECT_EQ(next_mode(RenderMode::Text, 1, false), RenderMode::Text);
  EXPECT_EQ(next_mode(RenderMode::Sextant, -1, false), RenderMode::Text);
}

TEST(PixelGrid, IsTheCellsTimesTheModesPixelsWithAMarginOfOneCell) {
  const RasterGeometry braille = pixel_grid({80, 24, 2.0}, RenderMode::Braille);
  EXPECT_EQ(braille, (RasterGeometry{160, 96, 1.0, 2.0, 4.0}));
  EXPECT_EQ(pixel_grid({80, 24, 2.0}, RenderMode::Half), (RasterGeometry{80, 48, 1.0, 1.0, 2.0}));
  EXPECT_EQ(pixel_grid({80, 24, 2.0}, RenderMode::Sextant).pixel_aspect, 4.0 / 3.0);
  EXPECT_EQ(pixel_grid({80, 24, 2.0}, RenderMode::Text), (RasterGeometry{80, 24, 2.0, 1.0, 1.0}));
  EXPECT_EQ(pixel_grid({-3, 5, 2.0}, RenderMode::Quadrant).width, 0);
}

TEST(SubCellModes, FaceOnIsRoundOnScreen) {
  for (RenderMode mode : kSubCellModes) {
    const CellGrid cells{150, 50, 2.0};
    const Picture picture = draw_cells(mode, cells, Projection::Orthographic, {});
    const Bounds box = covered_bounds(picture.raster);
    // Across and down in cell widths: a cell is twice as tall as wide.
    const ModeSpec& spec = mode_spec(mode);
    const double across = (box.right - box.left + 1.0) / spec.pixels_wide;
    const double down = (box.bottom - box.top + 1.0) / spec.pixels_tall * cells.cell_aspect;
    EXPECT_NEAR(across / down, 1.0, 0.03) << name_of(mode);
  }
}

TEST(SubCellModes, KeepOneEmptyCellOnEverySideAtEveryOrientationAndRadius) {
  for (RenderMode mode : kSubCellModes) {
    const ModeSpec& spec = mode_spec(mode);
    for (CellGrid cells : {CellGrid{20, 6, 2.0}, CellGrid{80, 24, 2.0}, CellGrid{37, 41, 2.0},
                           CellGrid{80, 24, 1.0}}) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        for (double major_radius : {kMinMajorRadius, 2.0, kMaxMajorRadius}) {
          for (const EulerAngles& angles : test_orientations(20)) {
            const Raster r = draw_cells(mode, cells, projection, angles, major_radius).raster;
            bool clean = true;
            for (int x = 0; x < r.width(); ++x) {
              for (int edge = 0; edge < spec.pixels_tall; ++edge) {
                clean = clean && !r.covered(x, edge) && !r.covered(x, r.height() - 1 - edge);
              }
            }
            for (int y = 0; y < r.height(); ++y) {
              for (int edge = 0; edge < spec.pixels_wide; ++edge) {
                clean = clean && !r.covered(edge, y) && !r.covered(r.width() - 1 - edge, y);
              }
            }
            ASSERT_TRUE(clean) << name_of(mode) << " "
                               << describe(major_radius, projection, r.geometry(), angles);
          }
        }
      }
    }
  }
}

TEST(SubCellModes, FillMostOfTheScreenFaceOn) {
  for (RenderMode mode : kSubCellModes) {
    for (CellGrid cells : {CellGrid{40, 12, 2.0}, CellGrid{80, 24, 2.0}, CellGrid{200, 60, 2.0},
                           CellGrid{40, 60, 2.0}}) {
      for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const Raster r = draw_cells(mode, cells, projection, {}).raster;
        const Bounds box = covered_bounds(r);
        const double down = (box.bottom - box.top + 1.0) / r.height();
        const double across = (box.right - box.left + 1.0) / r.width();
        EXPECT_GE(std::max(down, across), 0.75)
            << name_of(mode) << " " << describe(2.0, projection, r.geometry(), {});
      }
    }
  }
}

TEST(SubCellModes, TheSampleLimitLeavesTheAutomaticDensityWhole) {
  // Up to 400x150 cells the samples stay within kMaxSampleSpacingPixels of each other at pixel
  // level: no mode's limit holds the density below the one asked for.
  for (const ModeSpec& spec : render_modes()) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      DonutState start;
      start.mode = spec.mode;
      start.projection = projection;
      const Model model(start, {400, 150, 2.0});
      EXPECT_EQ(model.density(), 1.0) << spec.name;
      EXPECT_LE(model.cloud().counts().total(), spec.max_samples) << spec.name;
    }
  }
}

// One test per mode, so that CTest runs them side by side.
class SubCellRays : public ::testing::TestWithParam<RenderMode> {};

TEST_P(SubCellRays, NoHolesAndRightDepthAndLightAgainstRayCastingFrom20x6To400x150) {
  const RenderMode mode = GetParam();
  for (CellGrid cells : {CellGrid{20, 6, 2.0}, CellGrid{80, 24, 2.0}, CellGrid{200, 60, 2.0},
                         CellGrid{400, 150, 2.0}}) {
    const RasterGeometry geometry = pixel_grid(cells, mode);
    // Large rasters: fewer orientations and every few rows, so that it stays quick.
    const int pixels = geometry.width * geometry.height;
    const int orientations = pixels > 200'000 ? 2 : pixels > 40'000 ? 3 : 6;
    const int row_step = std::max(1, pixels / 15'000);
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      for (const EulerAngles& angles : test_orientations(orientations)) {
        const Picture picture = draw_cells(mode, cells, projection, angles);
        const auto result = compare_with_rays(picture, 2.0, angles, kLightFromViewer, row_step);
        const std::string where = std::to_string(cells.columns) + "x" + std::to_string(cells.rows) +
                                  " cells, " + describe(2.0, projection, geometry, angles);
        EXPECT_GT(result.must_cover, 0) << where;
        expect_as_the_rays_see(result, where);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, SubCellRays, ::testing::ValuesIn(kSubCellModes),
                         [](const ::testing::TestParamInfo<RenderMode>& mode) {
                           return name_of(mode.param);
                         });

TEST(SubCellModes, NoDriftAfterManyFrames) {
  for (RenderMode mode : kSubCellModes) {
    DonutState start;
    start.mode = mode;
    Model model(start, {60, 20, 2.0});
    for (int i = 0; i < 100'000; ++i) {
      model.advance(1.0 / 30.0);
    }
    DonutState direct = start;
    direct.angles = model.angles();
    const Model fresh(direct, {60, 20, 2.0});
    const LuminanceRamp ramp("t", {".", "o", "@"}, "t");
    FrameRenderer a, b;
    EXPECT_EQ(a.render(model, ramp).to_text(), b.render(fresh, ramp).to_text()) << name_of(mode);
    EXPECT_EQ(model.cloud().counts(), fresh.cloud().counts());
  }
}

// The view asks for background colour pairs only for the modes whose cells carry two colours:
// the others would lose levels on a terminal short of pairs and gain nothing.
TEST(ModeDrawing, TwoColoursACellExactlyWhereTheComposerUsesBackgrounds) {
  const LuminanceRamp ramp("t", {".", "o", "@"}, "t");
  for (const ModeSpec& spec : render_modes()) {
    DonutState start;
    start.mode = spec.mode;
    start.angles = {0.7, 0.3, 0.2};
    const Model model(start, {57, 19, 2.0});
    FrameRenderer with;
    FrameRenderer without;
    const CellFrame& two = with.render(model, ramp, true, true);
    const CellFrame& one = without.render(model, ramp, true, false);
    bool uses_backgrounds = false;
    for (int y = 0; y < two.height(); ++y) {
      for (int x = 0; x < two.width(); ++x) {
        uses_backgrounds = uses_backgrounds || two.at(x, y).background != kNoShade ||
                           !(two.at(x, y) == one.at(x, y));
      }
    }
    EXPECT_EQ(mode_drawing(spec.mode).two_colours, uses_backgrounds) << spec.name;
  }
}

TEST(SubCellModes, AFrameHasTheTerminalsCellsAndOnlyTheModesGlyphs) {
  const LuminanceRamp ramp("t", {".", "o", "@"}, "t");
  for (RenderMode mode : kSubCellModes) {
    for (bool colour : {false, true}) {
      DonutState start;
      start.mode = mode;
      start.angles = {0.7, 0.3, 0.2};
      const Model model(start, {57, 19, 2.0});
      FrameRenderer renderer;
      const CellFrame& frame = renderer.render(model, ramp, colour);
      ASSERT_EQ(frame.width(), 57);
      ASSERT_EQ(frame.height(), 19);
      int drawn = 0;
      for (int y = 0; y < frame.height(); ++y) {
        for (int x = 0; x < frame.width(); ++x) {
          const Cell& cell = frame.at(x, y);
          const char32_t glyph = cell.glyph;
          // A space on a background shade is a cell of one colour (the colour block modes).
          if (glyph == U' ') {
            drawn += cell.background != kNoShade ? 1 : 0;
            EXPECT_TRUE(cell.background == kNoShade || (colour && mode != RenderMode::Braille))
                << name_of(mode);
            continue;
          }
          ++drawn;
          const bool blocks = glyph >= U'\u2580' && glyph <= U'\u259F';
          const bool sextant = glyph >= U'\U0001FB00' && glyph <= U'\U0001FB3B';
          const bool braille = glyph > U'\u2800' && glyph <= U'\u28FF';
          EXPECT_TRUE(mode == RenderMode::Braille ? braille : blocks || sextant)
              << name_of(mode) << " U+" << std::hex << static_cast<unsigned>(glyph);
          EXPECT_TRUE(mode == RenderMode::Sextant || !sextant) << name_of(mode);
          // In colour a glyph has a shade, or is the terminal's background on one; without,
          // none (a block glyph may be kReversed: drawn in reverse video, see Cell).
          EXPECT_EQ(cell.foreground != kNoShade ||
                        (cell.background != kNoShade && cell.background != kReversed),
                    colour)
              << name_of(mode);
        }
      }
      EXPECT_GT(drawn, 57 * 19 / 5) << name_of(mode);
    }
  }
}

}  // namespace
}  // namespace donut
