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

namespace {

// What the terminal shows for a palette colour at this depth, as 0xRRGGBB.
int shown_rgb(const PaletteColour& colour, ColourDepth depth) {
  switch (depth) {
    case ColourDepth::Eight:
      return eight_colour_rgb({static_cast<short>(colour.value), colour.intensity});
    case ColourDepth::Indexed: return xterm_rgb(static_cast<short>(colour.value));
    case ColourDepth::Direct: break;
  }
  return colour.value;
}

// Each shade's own colour (0 to 255): between the colours of the levels about it, in OKLab, as
// far along as the shade is between the middles of their shades; a level's middle shade is the
// level's colour.
std::vector<OkLab> shade_colours(const std::vector<OkLab>& levels) {
  std::vector<OkLab> colours;
  const double count = static_cast<double>(levels.size());
  for (int shade = 0; shade < 256; ++shade) {
    const double at = std::clamp((shade + 0.5) * count / 256.0 - 0.5, 0.0, count - 1.0);
    const std::size_t below = static_cast<std::size_t>(at);
    const std::size_t above = std::min(below + 1, levels.size() - 1);
    const double t = at - static_cast<double>(below);
    const OkLab& from = levels[below];
    const OkLab& to = levels[above];
    colours.push_back({from.lightness + (to.lightness - from.lightness) * t,
                       from.a + (to.a - from.a) * t, from.b + (to.b - from.b) * t});
  }
  return colours;
}

}  // namespace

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
  // How near two levels look is known for the palettes' own colours; the terminal's own are the
  // user's colour scheme, unknown here: those frames are written as they are (no shades).
  if (!chosen.terminal_colours) {
    for (const PaletteColour& level : plan.levels) {
      plan.seen.push_back(oklab_of(shown_rgb(level, depth)));
    }
    plan.shades = shade_colours(plan.seen);
  }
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

namespace {

// The shade a space in colour shows (its background: reversed, the shade behind it), or
// kNoShade for the terminal's own; kReversed where it is not a space in colour.
std::int16_t space_shade(const Cell& cell, const ColourPlan& plan, int x, int y) {
  if (cell.glyph != U' ' || cell.background == kReversed || plan.style_of(cell, x, y).pair == 0) {
    return kReversed;
  }
  if (cell.foreground == kNoShade) {
    return cell.background;
  }
  return plan.backgrounds ? cell.background : kNoShade;
}

// Whether `shown_shade` draws `shade`: the shade's own level, as ever, or another whose colour
// is within `threshold` of the shade's own.
bool shows_near(std::int16_t shade, std::int16_t shown_shade, const ColourPlan& plan,
                double threshold) {
  const auto at = static_cast<std::uint8_t>(shade);
  const std::size_t count = plan.levels.size();
  const std::size_t shown_level = palette_level(static_cast<std::uint8_t>(shown_shade), count);
  return palette_level(at, count) == shown_level ||
         oklab_distance(plan.shades[at], plan.seen[shown_level]) <= threshold;
}

}  // namespace

bool looks_alike(const Cell& cell, const Cell& shown, const ColourPlan& plan, double threshold,
                 int x, int y) {
  if (cell.glyph != shown.glyph) {
    return false;
  }
  // A space shows its background alone, however it is drawn (reverse video or a pair with it).
  if (const std::int16_t behind = space_shade(cell, plan, x, y);
      behind >= 0 && plan.shades.size() == 256) {
    const std::int16_t shown_behind = space_shade(shown, plan, x, y);
    if (shown_behind < 0) {
      return false;
    }
    return shows_near(behind, shown_behind, plan, threshold);
  }
  const CellStyle style = plan.style_of(cell, x, y);
  const CellStyle shown_style = plan.style_of(shown, x, y);
  if (plan.shades.size() != 256 || style.pair == 0 || shown_style.pair == 0) {
    return cell == shown ||
           (style.pair == 0 && shown_style.pair == 0 && cell.foreground == shown.foreground &&
            cell.background == shown.background);
  }
  if (style.reverse != shown_style.reverse || style.intensity != shown_style.intensity) {
    return false;
  }
  const auto near = [&](std::int16_t shade, std::int16_t shown_shade) {
    return shows_near(shade, shown_shade, plan, threshold);
  };
  if (cell.foreground == kNoShade) {  // reverse video: the background's level alone
    return near(cell.background, shown.background);
  }
  const bool background = plan.backgrounds && cell.background != kNoShade;
  const bool shown_background = plan.backgrounds && shown.background != kNoShade;
  return near(cell.foreground, shown.foreground) && background == shown_background &&
         (!background || near(cell.background, shown.background));
}

namespace {

// Levels from `low` to `high`.
struct Levels {
  std::size_t low = 0;
  std::size_t high = 0;
};

// The levels that may draw `shade`: its own, and those next to it of the same dim or bold whose
// colour is within `threshold` of the shade's own.
Levels levels_for(std::int16_t shade, const ColourPlan& plan, double threshold) {
  const auto at = static_cast<std::uint8_t>(shade);
  const std::size_t own = palette_level(at, plan.levels.size());
  const auto fits = [&](std::size_t level) {
    return plan.levels[level].intensity == plan.levels[own].intensity &&
           oklab_distance(plan.shades[at], plan.seen[level]) <= threshold;
  };
  Levels levels{own, own};
  while (levels.low > 0 && fits(levels.low - 1)) {
    --levels.low;
  }
  while (levels.high + 1 < plan.levels.size() && fits(levels.high + 1)) {
    ++levels.high;
  }
  return levels;
}

// Narrows `run` to the levels it shares with `levels`; false (and `run` as it was) when none.
bool narrow(Levels& run, const Levels& levels) {
  const Levels both{std::max(run.low, levels.low), std::min(run.high, levels.high)};
  if (both.low > both.high) {
    return false;
  }
  run = both;
  return true;
}

// The middle shade of `level`.
std::int16_t shade_of(const Levels& levels, std::size_t count) {
  const std::size_t level = (levels.low + levels.high) / 2;
  return static_cast<std::int16_t>((2 * level + 1) * 128 / count);
}

// Cells written one after the other in one pair: the pair's colour (the foreground's level,
// or the background's in reverse video) and its background's, each as the levels every cell
// of the run takes.
struct ColourRun {
  int start = 0;
  bool open = false;
  bool reverse = false;
  bool background = false;  // the pair has a background level
  Levels colour;
  Levels behind;
};

// The cells of the run from its start to `end` that are written (those not as shown) take
// its levels.
void close_run(ColourRun& run, Cell* cells, const Cell* before, int end, std::size_t count) {
  if (!run.open) {
    return;
  }
  run.open = false;
  for (int x = run.start; x < end; ++x) {
    if (before != nullptr && cells[x] == before[x]) {
      continue;  // left as shown: curses does not write it
    }
    if (run.reverse) {
      cells[x].background = shade_of(run.colour, count);
      continue;
    }
    cells[x].foreground = shade_of(run.colour, count);
    if (run.background) {
      cells[x].background = shade_of(run.behind, count);
    }
  }
}

void settle_row(Cell* cells, const Cell* before, int width, int row, const ColourPlan& plan,
                double threshold) {
  const std::size_t count = plan.levels.size();
  ColourRun run;
  for (int x = 0; x < width; ++x) {
    const Cell exact = cells[x];
    const bool kept = before != nullptr && looks_alike(exact, before[x], plan, threshold, x, row);
    if (kept) {
      cells[x] = before[x];
    }
    const CellStyle style = plan.style_of(cells[x], x, row);
    if (style.pair == 0 || plan.shades.size() != 256 || exact.background == kReversed) {
      if (!kept) {
        close_run(run, cells, before, x, count);
      }
      continue;
    }
    ColourRun cell;
    cell.start = x;
    cell.open = true;
    // A space on a shade shows no foreground: any pair with that background draws it.
    const bool space = !kept && plan.backgrounds && space_shade(exact, plan, x, row) >= 0;
    cell.reverse = style.reverse && !space;
    cell.background =
        space || (!style.reverse && plan.backgrounds && cells[x].background != kNoShade);
    // A cell kept as shown is not written unless curses writes it over rather than move past
    // it: then in its pair, which the run takes where it can.
    const double own = kept ? -1.0 : threshold;
    cell.colour =
        space ? Levels{0, count - 1}
              : levels_for(style.reverse ? cells[x].background : cells[x].foreground, plan, own);
    if (cell.background) {
      cell.behind = levels_for(cells[x].background, plan, own);
    }
    ColourRun joined = run;
    if (run.open && run.reverse == cell.reverse && run.background == cell.background &&
        narrow(joined.colour, cell.colour) &&
        (!cell.background || narrow(joined.behind, cell.behind))) {
      run = joined;
      continue;
    }
    if (!kept) {
      close_run(run, cells, before, x, count);
      run = cell;
    }
  }
  close_run(run, cells, before, width, count);
}

}  // namespace

void settle_frame(CellFrame& next, const CellFrame* shown, const ColourPlan& plan,
                  double threshold) {
  const bool known =
      shown != nullptr && shown->width() == next.width() && shown->height() == next.height();
  // Without background levels (text mode and braille, or few colours) a glyph's colour goes with
  // its brightness (a ramp's brighter character is never dimmer): all as it is. Dithered levels
  // (256 colours) stay as the dither put them: a settled cell would lose its share of the mean.
  if (next.width() == 0 || !plan.backgrounds || !plan.dither.empty()) {
    return;
  }
  for (int row = 0; row < next.height(); ++row) {
    settle_row(&next.at(0, row), known ? shown->row(row) : nullptr, next.width(), row, plan,
               threshold);
  }
}

}  // namespace donut
