// SPDX-License-Identifier: MIT
#include "donut/frame/screen_plan.hpp"

#include <algorithm>
#include <cstdint>

namespace donut {

Span span_to_write(const CellFrame& next, const CellFrame* shown, int row) {
  Span span{0, next.width()};
  if (shown == nullptr || shown->width() != next.width() || shown->height() != next.height() ||
      row == next.height() - 1) {
    return span;
  }
  const Cell* now = next.row(row);
  const Cell* before = shown->row(row);
  while (span.first < span.end && now[span.first] == before[span.first]) {
    ++span.first;
  }
  while (span.end > span.first && now[span.end - 1] == before[span.end - 1]) {
    --span.end;
  }
  return span;
}

std::size_t levels_that_fit(int budget, bool backgrounds) {
  std::size_t levels = 0;
  while (static_cast<long>(levels + 1) * static_cast<long>(backgrounds ? levels + 2 : 1) <=
             budget &&
         levels < 1024) {
    ++levels;
  }
  return levels;
}

int terminal_colour(const PaletteColour& colour, ColourDepth depth) {
  if (depth == ColourDepth::Direct && colour.value < 0x100) {
    return colour.value | 0x100;
  }
  return colour.value;
}

bool shows_backgrounds(bool wanted, const ColourTerminal& terminal) {
  // Eight colours have no dim or bold for the background: a background level would be as bright
  // as the brightest foreground of its hue. The block modes' backgrounds also draw glyphs in
  // reverse video (see Cell).
  return wanted && terminal.depth != ColourDepth::Eight && terminal.reverse;
}

ColourPlan plan_colours(std::size_t palette, bool backgrounds, const ColourTerminal& terminal) {
  ColourPlan plan;
  plan.backgrounds = shows_backgrounds(backgrounds, terminal);
  if (palette == kPaletteOff || palette >= colour_palettes().size() ||
      levels_that_fit(terminal.pair_budget, false) < 2) {
    return plan;
  }
  // The palette's colours at this depth, without the dim or bold this terminal cannot show. The
  // terminal's own colours on a direct-colour terminfo, whose numbers past 7 are 24-bit ones, are
  // 1-7 and, bold, the bright ones.
  const ColourPalette& chosen = colour_palettes()[palette];
  const ColourDepth depth = chosen.terminal_colours && terminal.depth == ColourDepth::Direct
                                ? ColourDepth::Eight
                                : terminal.depth;
  std::vector<PaletteColour> all;
  for (const PaletteColour& colour : palette_colours(chosen, depth)) {
    if ((colour.intensity != Intensity::Dim || terminal.dim_with_colour) &&
        (colour.intensity != Intensity::Bold || terminal.bold_with_colour)) {
      all.push_back(colour);
    }
  }
  plan.wanted_levels = all.size();
  const std::size_t levels =
      std::min(all.size(), levels_that_fit(terminal.pair_budget, plan.backgrounds));
  if (levels < 2) {
    return plan;
  }
  plan.depth = depth;
  plan.levels = evenly_picked(all, levels);
  plan.dither = dither_for(palette, plan.levels, depth);
  const std::size_t slots = plan.backgrounds ? levels + 1 : 1;
  for (std::size_t level = 0; level < levels; ++level) {
    for (std::size_t slot = 0; slot < slots; ++slot) {
      const int background =
          slot == 0 ? terminal.background : terminal_colour(plan.levels[slot - 1], depth);
      plan.pairs.push_back({static_cast<int>(1 + level * slots + slot),
                            terminal_colour(plan.levels[level], depth), background});
    }
  }
  return plan;
}

std::size_t ColourPlan::level_of(std::int16_t shade, int x, int y, int layer) const {
  const auto byte = static_cast<std::uint8_t>(shade);
  return dither.empty() ? palette_level(byte, levels.size()) : dither.level(byte, x, y, layer);
}

CellStyle ColourPlan::style_of(const Cell& cell, int x, int y) const {
  if (levels.empty() || (cell.foreground == kNoShade && cell.background == kNoShade)) {
    return {};
  }
  const std::size_t slots = backgrounds ? levels.size() + 1 : 1;
  if (cell.foreground == kNoShade) {
    // The glyph in the terminal's own background colour on the shade: its pair, reversed.
    const std::size_t level = level_of(cell.background, x, y, 1);
    return {static_cast<int>(1 + level * slots), Intensity::Normal, true};
  }
  const std::size_t level = level_of(cell.foreground, x, y, 0);
  const std::size_t slot =
      !backgrounds || cell.background == kNoShade ? 0 : 1 + level_of(cell.background, x, y, 1);
  return {static_cast<int>(1 + level * slots + slot), levels[level].intensity, false};
}

}  // namespace donut
