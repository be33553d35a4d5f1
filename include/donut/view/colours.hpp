// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/frame/cell_frame.hpp"
#include "donut/frame/screen_plan.hpp"

namespace donut::view {

// The picture's colours on this terminal: the colour pairs of the palette in use as
// plan_colours() plans them for what this terminal has, set up in curses when the palette or the
// need for backgrounds changes, never per frame.
class TerminalColours {
 public:
  // Reads what the terminal has (colours, pairs, which attributes go with colour). Call on
  // every entry into curses mode; it forgets the pairs set up before.
  void start();

  // Sets up `palette`'s pairs (index into colour_palettes()), with background levels too when
  // `backgrounds` (the block modes) and the terminal has more than 8 colours. Cheap when nothing
  // changed.
  void use(std::size_t palette, bool backgrounds);
  // Whether the pairs in use have background levels: what the composers may use.
  bool backgrounds() const { return plan_.backgrounds; }

  // Whether the palette in use shows in colour here.
  bool shown() const { return !plan_.levels.empty(); }
  // Whether a palette could show here at all (a colour terminal with pairs to spare).
  bool available(std::size_t palette) const;
  // Levels in use, and whether that is fewer than the palette has at this depth.
  std::size_t levels() const { return plan_.levels.size(); }
  bool fewer_levels() const { return plan_.levels.size() < plan_.wanted_levels; }
  ColourDepth depth() const { return terminal_.depth; }
  // Changes whenever the pairs are set up anew: cells drawn before may now show other colours.
  unsigned generation() const { return generation_; }

  // The attributes and pair that draw `cell` (its shades through the palette in use).
  struct Style {
    unsigned long attributes = 0;  // attr_t
    int pair = 0;
  };
  Style style_of(const Cell& cell, int x, int y) const;  // the cell at (x, y)
  // The plan of the pairs in use.
  const ColourPlan& plan() const { return plan_; }

 private:
  void set_up_pairs(bool backgrounds);

  bool colour_terminal_ = false;
  ColourTerminal terminal_;
  std::size_t palette_ = kPaletteOff;
  bool set_up_ = false;
  unsigned generation_ = 0;
  ColourPlan plan_;
};

}  // namespace donut::view
