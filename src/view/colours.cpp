// SPDX-License-Identifier: MIT
#include "donut/view/colours.hpp"

#include <curses.h>

#include <algorithm>

#include "donut/view/terminfo.hpp"

namespace donut::view {
namespace {

attr_t attribute_of(Intensity intensity) {
  switch (intensity) {
    case Intensity::Dim: return A_DIM;
    case Intensity::Bold: return A_BOLD;
    case Intensity::Normal: break;
  }
  return A_NORMAL;
}

}  // namespace

void TerminalColours::start() {
  ++generation_;
  plan_ = {};
  terminal_ = {};
  set_up_ = false;
  colour_terminal_ = has_colors() && start_color() != ERR;
  if (!colour_terminal_) {
    return;
  }
  terminal_.background = use_default_colors() == OK ? -1 : COLOR_BLACK;
  terminal_.depth = COLORS > 256    ? ColourDepth::Direct  // colour numbers are 0xRRGGBB
                    : COLORS >= 256 ? ColourDepth::Indexed
                                    : ColourDepth::Eight;
  terminal_.pair_budget = COLOR_PAIRS - 1;  // pair 0 is the terminal's own colours
  // Some terminals drop dim or bold next to a colour (terminfo's ncv bits 16 and 32).
  const int no_colour_with = terminfo_number("ncv");
  const auto goes_with_colour = [no_colour_with](attr_t attribute, int ncv_bit) {
    return (term_attrs() & attribute) != 0 &&
           (no_colour_with < 0 || (no_colour_with & ncv_bit) == 0);
  };
  terminal_.dim_with_colour = goes_with_colour(A_DIM, 16);
  terminal_.bold_with_colour = goes_with_colour(A_BOLD, 32);
  terminal_.reverse = (term_attrs() & A_REVERSE) != 0;
}

bool TerminalColours::available(std::size_t palette) const {
  return colour_terminal_ && palette != kPaletteOff && palette < colour_palettes().size() &&
         levels_that_fit(terminal_.pair_budget, false) >= 2;
}

void TerminalColours::use(std::size_t palette, bool backgrounds) {
  backgrounds = shows_backgrounds(backgrounds, terminal_);
  if (set_up_ && palette == palette_ && backgrounds == plan_.backgrounds) {
    return;
  }
  palette_ = palette;
  set_up_ = true;
  set_up_pairs(backgrounds);
}

// Sets up the pairs plan_colours() plans, and uses none when curses refuses one: plain rather
// than half set up.
void TerminalColours::set_up_pairs(bool backgrounds) {
  ++generation_;
  if (!colour_terminal_) {
    plan_ = {};
    plan_.backgrounds = backgrounds;
    return;
  }
  plan_ = plan_colours(palette_, backgrounds, terminal_);
  for (const ColourPair& pair : plan_.pairs) {
    if (init_extended_pair(pair.number, pair.foreground, pair.background) == ERR) {
      plan_.levels.clear();
      plan_.pairs.clear();
      return;
    }
  }
}

TerminalColours::Style TerminalColours::style_of(const Cell& cell, int x, int y) const {
  const CellStyle style = plan_.style_of(cell, x, y);
  return {style.reverse ? A_REVERSE : attribute_of(style.intensity), style.pair};
}

}  // namespace donut::view
