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

// The terminal's colour number for a palette colour at this depth. Direct colours below 0x100
// would read as palette indexes on some terminals (xterm-direct256): one step of green more
// keeps them colours.
int terminal_colour(const PaletteColour& colour, ColourDepth depth) {
  if (depth == ColourDepth::Direct && colour.value < 0x100) {
    return colour.value | 0x100;
  }
  return colour.value;
}

// The most levels whose pairs fit in `budget`: each level once, or with every background level
// and none as well.
std::size_t levels_that_fit(int budget, bool backgrounds) {
  std::size_t levels = 0;
  while (static_cast<long>(levels + 1) * static_cast<long>(backgrounds ? levels + 2 : 1) <=
             budget &&
         levels < 1024) {
    ++levels;
  }
  return levels;
}

}  // namespace

void TerminalColours::start() {
  ++generation_;
  colours_.clear();
  intensity_.clear();
  set_up_ = false;
  colour_terminal_ = has_colors() && start_color() != ERR;
  if (!colour_terminal_) {
    return;
  }
  background_ = use_default_colors() == OK ? -1 : COLOR_BLACK;
  depth_ = COLORS > 256    ? ColourDepth::Direct  // colour numbers are 0xRRGGBB
           : COLORS >= 256 ? ColourDepth::Indexed
                           : ColourDepth::Eight;
  pair_budget_ = COLOR_PAIRS - 1;  // pair 0 is the terminal's own colours
  // Some terminals drop dim or bold next to a colour (terminfo's ncv bits 16 and 32).
  const int no_colour_with = terminfo_number("ncv");
  const auto goes_with_colour = [no_colour_with](attr_t attribute, int ncv_bit) {
    return (term_attrs() & attribute) != 0 &&
           (no_colour_with < 0 || (no_colour_with & ncv_bit) == 0);
  };
  dim_with_colour_ = goes_with_colour(A_DIM, 16);
  bold_with_colour_ = goes_with_colour(A_BOLD, 32);
}

bool TerminalColours::available(std::size_t palette) const {
  return colour_terminal_ && palette != kPaletteOff && palette < colour_palettes().size() &&
         levels_that_fit(pair_budget_, false) >= 2;
}

void TerminalColours::use(std::size_t palette, bool backgrounds) {
  // Eight colours have no dim or bold for the background: a background level would be as bright
  // as the brightest foreground of its hue.
  // The block modes' backgrounds also draw glyphs in reverse video (see Cell).
  backgrounds = backgrounds && depth_ != ColourDepth::Eight && (term_attrs() & A_REVERSE) != 0;
  if (set_up_ && palette == palette_ && backgrounds == backgrounds_) {
    return;
  }
  palette_ = palette;
  backgrounds_ = backgrounds;
  set_up_ = true;
  set_up_pairs();
}

void TerminalColours::set_up_pairs() {
  ++generation_;
  colours_.clear();
  intensity_.clear();
  wanted_levels_ = 0;
  if (!available(palette_)) {
    return;
  }
  // The palette's colours at this depth, without the dim or bold this terminal cannot show.
  std::vector<PaletteColour> all;
  for (const PaletteColour& colour : palette_colours(colour_palettes()[palette_], depth_)) {
    if ((colour.intensity != Intensity::Dim || dim_with_colour_) &&
        (colour.intensity != Intensity::Bold || bold_with_colour_)) {
      all.push_back(colour);
    }
  }
  wanted_levels_ = all.size();
  const std::size_t levels = std::min(all.size(), levels_that_fit(pair_budget_, backgrounds_));
  if (levels < 2) {
    return;
  }
  const std::vector<PaletteColour> picked = evenly_picked(all, levels);
  const std::size_t slots = backgrounds_ ? levels + 1 : 1;
  for (std::size_t level = 0; level < levels; ++level) {
    for (std::size_t slot = 0; slot < slots; ++slot) {
      const int pair = static_cast<int>(1 + level * slots + slot);
      const int background = slot == 0 ? background_ : terminal_colour(picked[slot - 1], depth_);
      if (init_extended_pair(pair, terminal_colour(picked[level], depth_), background) == ERR) {
        return;  // plain rather than half set up: colours_ stays empty
      }
    }
  }
  colours_ = picked;
  for (const PaletteColour& colour : colours_) {
    intensity_.push_back(attribute_of(colour.intensity));
  }
}

TerminalColours::Style TerminalColours::style_of(const Cell& cell) const {
  if (colours_.empty() || (cell.foreground == kNoShade && cell.background == kNoShade)) {
    return {};
  }
  const std::size_t levels = colours_.size();
  const std::size_t slots = backgrounds_ ? levels + 1 : 1;
  if (cell.foreground == kNoShade) {
    // The glyph in the terminal's own background colour on the shade: its pair, reversed.
    const std::size_t level = palette_level(static_cast<std::uint8_t>(cell.background), levels);
    return {A_REVERSE, static_cast<int>(1 + level * slots)};
  }
  const std::size_t level = palette_level(static_cast<std::uint8_t>(cell.foreground), levels);
  const std::size_t slot =
      !backgrounds_ || cell.background == kNoShade
          ? 0
          : 1 + palette_level(static_cast<std::uint8_t>(cell.background), levels);
  return {intensity_[level], static_cast<int>(1 + level * slots + slot)};
}

}  // namespace donut::view
