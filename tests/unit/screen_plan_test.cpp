// SPDX-License-Identifier: MIT
// The view without a terminal (issue 17): what the screen writes of each frame (span_to_write)
// and in which colours (plan_colours), checked as FTXUI checks its screen: a virtual terminal
// that is sent only the spans must show what it shows when sent every cell, frame after frame.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/frame/screen_plan.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/scene/model.hpp"

namespace donut {
namespace {

// What a terminal cell shows: its glyph, the colours it is drawn in, and their dim or bold.
struct Shown {
  char32_t glyph = U' ';
  int foreground = -1;
  int background = -1;
  Intensity intensity = Intensity::Normal;

  friend bool operator==(const Shown&, const Shown&) = default;
};

// A terminal as curses would drive it: pairs set up by number, cells written with a pair, an
// intensity and reverse video. Pair 0 is the terminal's own colours.
class VirtualTerminal {
 public:
  VirtualTerminal(int width, int height, const ColourPlan& plan)
      : width_(width), plan_(plan), cells_(static_cast<std::size_t>(width * height)) {
    for (const ColourPair& pair : plan.pairs) {
      EXPECT_TRUE(pairs_.emplace(pair.number, pair).second) << "pair " << pair.number << " twice";
    }
  }

  void write(const CellFrame& frame, int row, Span span) {
    ASSERT_LE(0, span.first);
    ASSERT_LE(span.end, frame.width());
    for (int x = span.first; x < span.end; ++x) {
      const Cell& cell = frame.at(x, row);
      const CellStyle style = plan_.style_of(cell, x, row);
      Shown shown{cell.glyph, -1, -1, style.intensity};
      if (style.pair != 0) {
        const auto pair = pairs_.find(style.pair);
        ASSERT_NE(pair, pairs_.end()) << "pair " << style.pair << " was never set up";
        shown.foreground = pair->second.foreground;
        shown.background = pair->second.background;
      }
      if (style.reverse) {
        std::swap(shown.foreground, shown.background);
      }
      cells_[static_cast<std::size_t>(row * width_ + x)] = shown;
    }
  }
  const Shown& at(int x, int y) const { return cells_[static_cast<std::size_t>(y * width_ + x)]; }
  bool operator==(const VirtualTerminal& other) const { return cells_ == other.cells_; }

 private:
  int width_;
  const ColourPlan& plan_;
  std::map<int, ColourPair> pairs_;
  std::vector<Shown> cells_;
};

// Every cell shows its shades in their levels' colours, as the plan has them at this depth.
void expect_shades_shown(const VirtualTerminal& terminal, const CellFrame& frame,
                         const ColourPlan& plan, const ColourTerminal& colours) {
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const auto colour_of = [&](std::int16_t shade, int layer) {
        return terminal_colour(plan.levels[plan.level_of(shade, x, y, layer)], plan.depth);
      };
      const Cell& cell = frame.at(x, y);
      const Shown& shown = terminal.at(x, y);
      Shown expected{cell.glyph, -1, -1, Intensity::Normal};
      if (cell.foreground != kNoShade) {
        expected.foreground = colour_of(cell.foreground, 0);
        expected.background = plan.backgrounds && cell.background != kNoShade
                                  ? colour_of(cell.background, 1)
                                  : colours.background;
        expected.intensity = plan.levels[plan.level_of(cell.foreground, x, y, 0)].intensity;
      } else if (cell.background != kNoShade) {
        expected = {cell.glyph, colours.background, colour_of(cell.background, 1),
                    Intensity::Normal};
      }
      ASSERT_EQ(shown, expected) << "cell " << x << "," << y;
    }
  }
}

LuminanceRamp classic_ramp() {
  return LuminanceRamp("classic", {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"},
                       "screen_plan_test");
}

struct Depth {
  const char* name;
  ColourTerminal terminal;
};

// An xterm's 8 colours and 64 pairs, xterm-256color's 256 and 32767 pairs (and a console's 256
// with only 255), xterm-direct's 24-bit colours.
const Depth kDepths[] = {
    {"eight", {ColourDepth::Eight, 63, -1, true, true, true}},
    {"indexed", {ColourDepth::Indexed, 32767, -1, true, true, true}},
    {"indexed_few_pairs", {ColourDepth::Indexed, 255, 0, false, true, true}},
    {"direct", {ColourDepth::Direct, 32767, -1, true, false, true}},
};

// Changes some cells at random: glyphs from a small set, any shade or none.
void scramble(CellFrame& frame, std::mt19937& random) {
  static constexpr char32_t kGlyphs[] = {U' ', U'.', U'@', U'\u2580', U'\u2588', U'\u28ff'};
  std::uniform_int_distribution<int> cell(0, frame.width() * frame.height() - 1);
  std::uniform_int_distribution<int> shade(-1, 255);
  std::uniform_int_distribution<int> glyph(0, std::size(kGlyphs) - 1);
  const int changes = std::uniform_int_distribution<int>(0, 20)(random);
  for (int i = 0; i < changes; ++i) {
    Cell& changed = frame.cells()[cell(random)];
    changed = {kGlyphs[glyph(random)], static_cast<std::int16_t>(shade(random)),
               static_cast<std::int16_t>(shade(random))};
  }
}

// Hundreds of frames of one mode on one terminal: each one sent as spans over the last must show
// as if sent whole.
void check_frames(RenderMode mode, std::size_t palette, const Depth& depth, unsigned seed) {
  const bool wants_backgrounds = mode != RenderMode::Text && mode != RenderMode::Braille;
  const ColourPlan plan = plan_colours(palette, wants_backgrounds, depth.terminal);
  ASSERT_GE(plan.levels.size(), 2U);
  ASSERT_LE(static_cast<int>(plan.pairs.size()), depth.terminal.pair_budget);
  DonutState start;
  start.mode = mode;
  Model model(start, {40, 12, 2.0});
  const LuminanceRamp ramp = classic_ramp();
  FrameRenderer renderer;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> step(0.0, 0.5);
  CellFrame shown;
  VirtualTerminal patched(40, 12, plan);
  for (int index = 0; index < 300; ++index) {
    model.advance(step(random));
    CellFrame next = renderer.render(model, ramp, true, plan.backgrounds);
    if (index % 4 == 1) {
      scramble(next, random);
    }
    const bool first = index == 0;
    VirtualTerminal whole(40, 12, plan);
    for (int row = 0; row < next.height(); ++row) {
      const Span span = span_to_write(next, first ? nullptr : &shown, row);
      if (!first && span.first < span.end && row != next.height() - 1) {
        // No wider than the change: its first and last cells differ from what is shown.
        EXPECT_NE(next.at(span.first, row), shown.at(span.first, row));
        EXPECT_NE(next.at(span.end - 1, row), shown.at(span.end - 1, row));
      }
      patched.write(next, row, span);
      whole.write(next, row, {0, next.width()});
    }
    ASSERT_TRUE(patched == whole) << "frame " << index;
    expect_shades_shown(patched, next, plan, depth.terminal);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
    shown = next;
  }
}

struct PlanCase {
  RenderMode mode;
  Depth depth;
};

class EveryModeAndDepth : public ::testing::TestWithParam<PlanCase> {};

TEST_P(EveryModeAndDepth, SpansOverTheLastFrameShowTheNextOne) {
  const PlanCase c = GetParam();
  for (std::size_t palette = 1; palette < colour_palettes().size(); ++palette) {
    SCOPED_TRACE(std::string(colour_palettes()[palette].name));
    check_frames(c.mode, palette, c.depth, static_cast<unsigned>(palette * 7919));
  }
}

std::vector<PlanCase> every_mode_and_depth() {
  std::vector<PlanCase> cases;
  for (const ModeSpec& mode : render_modes()) {
    for (const Depth& depth : kDepths) {
      cases.push_back({mode.mode, depth});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Frames, EveryModeAndDepth, ::testing::ValuesIn(every_mode_and_depth()),
                         [](const ::testing::TestParamInfo<PlanCase>& c) {
                           return std::string(mode_spec(c.param.mode).name) + "_" +
                                  c.param.depth.name;
                         });

// What curses sends for a frame written over what the terminal shows, counted the way it sends
// 24-bit colour: each cell that differs from what the terminal holds, its glyph (3 bytes of UTF-8
// for the block and braille glyphs); a colour change, both colours of the new pair (38:2::R:G:B
// and 48:2::R:G:B, 40 bytes); a jump over cells it leaves alone, a cursor move (8 bytes).
struct Sent {
  long bytes = 0;
  long colour_changes = 0;
  long cells = 0;
};

void count_sent(const CellFrame& next, const CellFrame* shown, const ColourPlan& plan, Sent& sent) {
  for (int row = 0; row < next.height(); ++row) {
    int pair = -1;
    bool jumped = true;
    for (int x = 0; x < next.width(); ++x) {
      const Cell& cell = next.at(x, row);
      if (shown != nullptr &&
          plan.style_of(cell, x, row) == plan.style_of(shown->at(x, row), x, row) &&
          cell.glyph == shown->at(x, row).glyph) {
        jumped = true;  // the same cell: curses leaves it
        continue;
      }
      const int now = plan.style_of(cell, x, row).pair;
      sent.bytes += (jumped ? 8 : 0) + (now != pair ? 40 : 0) + 3;
      sent.colour_changes += now != pair ? 1 : 0;
      sent.cells += 1;
      pair = now;
      jumped = false;
    }
  }
}

// The colour numbers a plan's pairs use, as the terminal shows them, in OKLab; -1 (the
// terminal's own) stays out.
std::map<int, OkLab> seen_colours(const ColourPlan& plan, const ColourTerminal& terminal) {
  std::map<int, OkLab> seen;
  for (std::size_t level = 0; level < plan.seen.size(); ++level) {
    seen[terminal_colour(plan.levels[level], terminal.depth)] = plan.seen[level];
  }
  return seen;
}

// A shade's own colour: between those of the two levels about it, as far along as the shade is
// between their middle shades.
OkLab exact_colour(const ColourPlan& plan, std::int16_t shade) {
  const double levels = static_cast<double>(plan.seen.size());
  const double at = std::clamp((shade + 0.5) / 256.0 * levels - 0.5, 0.0, levels - 1.0);
  const auto below = static_cast<std::size_t>(at);
  const OkLab& from = plan.seen[below];
  const OkLab& to = plan.seen[std::min(below + 1, plan.seen.size() - 1)];
  const double t = at - static_cast<double>(below);
  return {from.lightness + t * (to.lightness - from.lightness), from.a + t * (to.a - from.a),
          from.b + t * (to.b - from.b)};
}

// Each cell shows its glyph and its dim or bold exactly, and each of its colours either as its
// level (as expect_shades_shown has it) or within `threshold` of its shade's own colour; a space,
// its background.
void expect_shades_near(const VirtualTerminal& terminal, const CellFrame& frame,
                        const ColourPlan& plan, const ColourTerminal& colours, double threshold) {
  VirtualTerminal exact(frame.width(), frame.height(), plan);
  for (int row = 0; row < frame.height(); ++row) {
    exact.write(frame, row, {0, frame.width()});
  }
  const std::map<int, OkLab> seen = seen_colours(plan, colours);
  const auto near = [&](int shown, int wanted, std::int16_t shade) {
    return shown == wanted ||
           (shade >= 0 && !plan.seen.empty() && seen.contains(shown) &&
            oklab_distance(seen.at(shown), exact_colour(plan, shade)) <= threshold);
  };
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const Cell& cell = frame.at(x, y);
      const Shown& shown = terminal.at(x, y);
      const Shown& wanted = exact.at(x, y);
      ASSERT_EQ(shown.glyph, wanted.glyph) << "cell " << x << "," << y;
      const bool reversed = cell.foreground == kNoShade;
      // A space shows no foreground, nor its dim or bold: its background alone.
      if (cell.glyph != U' ') {
        ASSERT_EQ(shown.intensity, wanted.intensity) << "cell " << x << "," << y;
        ASSERT_TRUE(near(shown.foreground, wanted.foreground, reversed ? -1 : cell.foreground))
            << "cell " << x << "," << y;
      }
      ASSERT_TRUE(near(shown.background, wanted.background,
                       reversed || plan.backgrounds ? cell.background : -1))
          << "cell " << x << "," << y;
    }
  }
}

// Frames of the default spin at 30 fps, settled over what the terminal shows and written as
// spans: what shows stays within the threshold of each frame; returns what curses would send.
Sent settled_frames(RenderMode mode, std::size_t palette, const Depth& depth, CellGrid size,
                    int frames, double threshold) {
  const ColourPlan plan = plan_colours(
      palette, mode != RenderMode::Text && mode != RenderMode::Braille, depth.terminal);
  EXPECT_GE(plan.levels.size(), 2U);
  DonutState start;
  start.mode = mode;
  Model model(start, size);
  const LuminanceRamp ramp = classic_ramp();
  FrameRenderer renderer;
  CellFrame shown;
  VirtualTerminal terminal(size.columns, size.rows, plan);
  Sent sent;
  for (int index = 0; index < frames; ++index) {
    model.advance(1.0 / kDefaultFps);
    const CellFrame& exact = renderer.render(model, ramp, true, plan.backgrounds);
    CellFrame next = exact;
    const CellFrame* before = index == 0 ? nullptr : &shown;
    if (threshold > 0.0) {
      settle_frame(next, before, plan, threshold);
    }
    count_sent(next, before, plan, sent);
    for (int row = 0; row < next.height(); ++row) {
      terminal.write(next, row, span_to_write(next, before, row));
    }
    expect_shades_near(terminal, exact, plan, depth.terminal, threshold);
    if (::testing::Test::HasFailure()) {
      return sent;
    }
    shown = next;
  }
  return sent;
}

// Over three seconds of the default spin, each block mode and palette in 256 and in 24-bit colour:
// what shows stays within the threshold of each frame (settled_frames checks every frame), and
// less is sent: in 24-bit colour, whose levels are about the threshold apart, at most 0.85 of it
// (0.70 to 0.81 when this was written). At 256 colours the levels are dithered, and the dither's
// frames are sent as they are, as are the terminal's own colours'.
TEST(SettleFrame, WhatShowsStaysWithinTheThresholdAndLessIsSent) {
  for (const RenderMode mode : {RenderMode::Half, RenderMode::Quadrant, RenderMode::Sextant}) {
    for (std::size_t palette = 1; palette < colour_palettes().size(); ++palette) {
      for (const Depth& depth : {kDepths[1], kDepths[3]}) {
        SCOPED_TRACE(std::string(mode_spec(mode).name) + " " +
                     std::string(colour_palettes()[palette].name) + " " + depth.name);
        const Sent exact = settled_frames(mode, palette, depth, {100, 30, 2.0}, 90, 0.0);
        const Sent settled =
            settled_frames(mode, palette, depth, {100, 30, 2.0}, 90, kUnseenColourDifference);
        const bool dithered = !plan_colours(palette, true, depth.terminal).dither.empty();
        EXPECT_LE(settled.bytes, exact.bytes);
        if (dithered || colour_palettes()[palette].terminal_colours) {
          EXPECT_EQ(settled.colour_changes, exact.colour_changes);
          continue;
        }
        EXPECT_LT(settled.colour_changes, exact.colour_changes);
        if (depth.terminal.depth == ColourDepth::Direct) {
          EXPECT_LE(static_cast<double>(settled.bytes), 0.85 * static_cast<double>(exact.bytes));
        }
      }
    }
  }
}

// Text mode keeps every colour: a brighter glyph never shows a dimmer colour.
TEST(SettleFrame, TextModeIsLeftAsItIs) {
  for (const Depth& depth : {kDepths[1], kDepths[3]}) {
    const Sent exact = settled_frames(RenderMode::Text, 2, depth, {100, 30, 2.0}, 30, 0.0);
    const Sent settled =
        settled_frames(RenderMode::Text, 2, depth, {100, 30, 2.0}, 30, kUnseenColourDifference);
    EXPECT_EQ(settled.bytes, exact.bytes) << depth.name;
  }
}

// The terminal's own 16 colours are the user's scheme: how near two of them look is unknown, so
// their frames are sent as they are (their levels all looked alike once, and the whole donut
// became one colour).
TEST(SettleFrame, TheTerminalsOwnColoursAreLeftAsTheyAre) {
  const std::size_t ansi = find_palette("ansi");
  ASSERT_LT(ansi, colour_palettes().size());
  for (const Depth& depth : {kDepths[1], kDepths[3]}) {
    const Sent exact = settled_frames(RenderMode::Half, ansi, depth, {100, 30, 2.0}, 30, 0.0);
    const Sent settled =
        settled_frames(RenderMode::Half, ansi, depth, {100, 30, 2.0}, 30, kUnseenColourDifference);
    EXPECT_EQ(settled.colour_changes, exact.colour_changes) << depth.name;
    EXPECT_EQ(settled.bytes, exact.bytes) << depth.name;
  }
}

// One frame of 24-bit half blocks at 200x60 over the one before it, counted as curses sends it.
TEST(SettleFrame, AFrameIn24BitHalfBlocksAt200x60SendsLess) {
  const Sent exact = settled_frames(RenderMode::Half, 2, kDepths[3], {200, 60, 2.0}, 2, 0.0);
  const Sent settled =
      settled_frames(RenderMode::Half, 2, kDepths[3], {200, 60, 2.0}, 2, kUnseenColourDifference);
  std::printf("two frames at 200x60: %ld bytes, settled %ld (%.2fx)\n", exact.bytes, settled.bytes,
              static_cast<double>(settled.bytes) / static_cast<double>(exact.bytes));
  EXPECT_LE(static_cast<double>(settled.bytes), 0.75 * static_cast<double>(exact.bytes));
}

TEST(SpanToWrite, WholeRowsWithoutAFrameOfTheSameSizeAndOnTheStatusRow) {
  CellFrame next;
  next.resize(10, 3);
  CellFrame shown = next;
  EXPECT_EQ(span_to_write(next, &shown, 0).first, span_to_write(next, &shown, 0).end);
  EXPECT_EQ(span_to_write(next, &shown, 2).end - span_to_write(next, &shown, 2).first, 10);
  EXPECT_EQ(span_to_write(next, nullptr, 0).end, 10);
  shown.resize(10, 4);
  EXPECT_EQ(span_to_write(next, &shown, 0).end - span_to_write(next, &shown, 0).first, 10);
  shown.resize(10, 3);
  next.at(3, 1).glyph = U'x';
  next.at(6, 1).foreground = 4;
  const Span span = span_to_write(next, &shown, 1);
  EXPECT_EQ(span.first, 3);
  EXPECT_EQ(span.end, 7);
}

TEST(PlanColours, EightColoursHaveNoBackgroundLevels) {
  const ColourPlan plan = plan_colours(1, true, kDepths[0].terminal);
  EXPECT_FALSE(plan.backgrounds);
  EXPECT_EQ(plan.pairs.size(), plan.levels.size());
  EXPECT_TRUE(plan_colours(1, true, kDepths[1].terminal).backgrounds);
  ColourTerminal no_reverse = kDepths[1].terminal;
  no_reverse.reverse = false;
  EXPECT_FALSE(plan_colours(1, true, no_reverse).backgrounds);
}

TEST(PlanColours, FewPairsMeanFewerLevelsAndNoneBelowTwo) {
  ColourTerminal terminal = kDepths[1].terminal;
  terminal.pair_budget = 29;  // 4 levels of 5 pairs each (none and 4 backgrounds) fit; 5 of 6 not
  const ColourPlan plan = plan_colours(1, true, terminal);
  EXPECT_EQ(plan.levels.size(), 4U);
  EXPECT_LT(plan.levels.size(), plan.wanted_levels);
  EXPECT_EQ(plan.pairs.size(), 20U);
  terminal.pair_budget = 1;
  EXPECT_TRUE(plan_colours(1, false, terminal).levels.empty());
  EXPECT_TRUE(plan_colours(kPaletteOff, false, kDepths[1].terminal).levels.empty());
}

TEST(PlanColours, DirectColoursBelow0x100StayColours) {
  EXPECT_EQ(terminal_colour({0x0000FF, Intensity::Normal}, ColourDepth::Direct), 0x1FF);
  EXPECT_EQ(terminal_colour({0x0000FF, Intensity::Normal}, ColourDepth::Indexed), 0xFF);
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// The mean luminance (linear light) of what a flat `shade` over a 64x64 patch shows, one cell
// after another, at 256 colours.
double mean_light(const ColourPlan& plan, std::int16_t shade, bool background) {
  double total = 0.0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::size_t level = plan.level_of(shade, x + 5, y + 3, background ? 1 : 0);
      total += luminance_of(xterm_rgb(static_cast<short>(plan.levels.at(level).value)));
    }
  }
  return total / (64.0 * 64.0);
}

// At 256 colours neighbouring shades would round to the same xterm colour and band; dithered
// between the two nearest, a flat region shows on average the 24-bit colour's luminance (within
// half a percent of the step between levels), in the foreground and the background alike.
TEST(LevelDither, AFlatShadeAveragesToItsTwentyFourBitColour) {
  const ColourTerminal xterm256{ColourDepth::Indexed, 32767, -1, true, true, true};
  for (const char* name : {"ice", "fire", "gray"}) {
    const std::size_t palette = find_palette(name);
    const ColourPlan plan = plan_colours(palette, true, xterm256);
    ASSERT_FALSE(plan.dither.empty()) << name;
    const std::vector<int>& targets = colour_palettes()[palette].colours24;
    double worst_rounded = 0.0;
    for (int shade = 0; shade < 256; shade += 3) {
      const double wanted =
          luminance_of(targets[palette_level(static_cast<std::uint8_t>(shade), targets.size())]);
      const double top = luminance_of(xterm_rgb(static_cast<short>(plan.levels.back().value)));
      const double bottom = luminance_of(xterm_rgb(static_cast<short>(plan.levels[0].value)));
      const double expected = std::clamp(wanted, bottom, top);
      for (bool background : {false, true}) {
        EXPECT_NEAR(mean_light(plan, static_cast<std::int16_t>(shade), background), expected, 0.002)
            << name << " shade " << shade;
      }
      const std::size_t rounded =
          palette_level(static_cast<std::uint8_t>(shade), plan.levels.size());
      worst_rounded = std::max(
          worst_rounded,
          std::abs(luminance_of(xterm_rgb(static_cast<short>(plan.levels[rounded].value))) -
                   expected));
    }
    EXPECT_GT(worst_rounded, 0.01) << name << ": rounding alone would be off";
  }
}

// The dither is the screen's: the same cell takes the same level frame after frame, and only
// 256 colours have it (24 bits have their colour; 8 colours and the terminal's own are the
// terminal's to show).
TEST(LevelDither, OnlyAt256ColoursAndFixedToTheScreen) {
  const std::size_t ice = find_palette("ice");
  const ColourTerminal xterm256{ColourDepth::Indexed, 32767, -1, true, true, true};
  const ColourPlan plan = plan_colours(ice, false, xterm256);
  const Cell cell{U'@', 100, kNoShade};
  EXPECT_EQ(plan.style_of(cell, 7, 9), plan.style_of(cell, 7, 9));
  std::set<int> pairs;
  for (int x = 0; x < 64; ++x) {
    pairs.insert(plan.style_of(cell, x, 0).pair);
  }
  EXPECT_EQ(pairs.size(), 2U) << "two neighbouring levels";
  EXPECT_TRUE(
      plan_colours(ice, false, {ColourDepth::Direct, 32767, -1, true, true, true}).dither.empty());
  EXPECT_TRUE(
      plan_colours(ice, false, {ColourDepth::Eight, 63, -1, true, true, true}).dither.empty());
  EXPECT_TRUE(plan_colours(find_palette("ansi"), false, xterm256).dither.empty());
}

}  // namespace
}  // namespace donut
