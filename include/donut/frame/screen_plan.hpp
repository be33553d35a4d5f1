// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/frame/cell_frame.hpp"
#include "donut/frame/level_dither.hpp"

namespace donut {

// What a terminal view writes of each frame and in which colours, without a terminal: the view
// hands curses exactly what these functions produce, and the unit tests check them against a
// virtual terminal.

// The cells [first, end) of one row to write again; first == end: none.
struct Span {
  int first = 0;
  int end = 0;
};

// The span of row `row` of `next` to write over what the screen shows, `shown` (nullptr: nothing
// known, or it no longer shows the cells it did). Every cell when there is no `shown` of the same
// size, and on the last row (the status line's, written every frame); elsewhere from the first
// cell that differs to the last one.
Span span_to_write(const CellFrame& next, const CellFrame* shown, int row);

// What the terminal says it has, as the colour-pair plan needs it.
struct ColourTerminal {
  ColourDepth depth = ColourDepth::Eight;
  int pair_budget = 0;  // pairs to set up (pair 0 is the terminal's own colours)
  int background = -1;  // the colour behind plain cells: -1, the terminal's own
  bool dim_with_colour = false;
  bool bold_with_colour = false;
  bool reverse = false;  // reverse video
};

// One colour pair to set up: its number, foreground and background colour (terminal numbers).
struct ColourPair {
  int number = 0;
  int foreground = 0;
  int background = 0;
};

// How a cell is drawn: the pair (0: the terminal's own colours), the level's dim or bold, and
// reverse video (the glyph in the terminal's background colour on the shade).
struct CellStyle {
  int pair = 0;
  Intensity intensity = Intensity::Normal;
  bool reverse = false;

  friend constexpr bool operator==(const CellStyle&, const CellStyle&) = default;
};

// The most levels whose pairs fit in `budget`: each level once, or with every background level
// and none as well.
std::size_t levels_that_fit(int budget, bool backgrounds);

// The terminal's colour number for a palette colour at this depth. Direct colours below 0x100
// would read as palette indexes on some terminals (xterm-direct256): one step of green more
// keeps them colours.
int terminal_colour(const PaletteColour& colour, ColourDepth depth);

// The pairs of one palette on one terminal, one per (foreground level, background level or none),
// quantised to the pairs the terminal has. Made when the palette or the need for backgrounds
// changes, never per frame; style_of() is what each frame asks.
struct ColourPlan {
  bool backgrounds = false;                // the pairs have background levels
  std::size_t wanted_levels = 0;           // the levels the palette has at this depth
  ColourDepth depth = ColourDepth::Eight;  // the levels' (the terminal's, but see plan_colours)
  std::vector<PaletteColour> levels;       // the levels in use, dimmest first (none: plain)
  std::vector<ColourPair> pairs;           // to set up, in order
  LevelDither dither;                      // between the levels, at 256 colours (level_dither.hpp)
  std::vector<OkLab> seen;                 // each level as the terminal shows it, in OKLab
  std::vector<OkLab> shades;               // each shade's own colour, between the levels' (256)

  // The level of a shade (0 to 255) of the cell at (x, y); `layer` 1 for its background.
  std::size_t level_of(std::int16_t shade, int x, int y, int layer) const;
  // The pair and attributes that draw `cell`, at (x, y) (its shades through the levels in use).
  CellStyle style_of(const Cell& cell, int x, int y) const;
};

// The plan for `palette` (an index into colour_palettes()) with background levels when
// `backgrounds` and the terminal shows them (more than 8 colours, and reverse video for the
// block modes' uncovered pixels). No levels when the palette is off or fewer than two fit. The
// terminal's own colours on a direct-colour terminal are at 8 colours (its terminfo's numbers
// past 7 are 24-bit ones); at 256 colours the levels are dithered.
ColourPlan plan_colours(std::size_t palette, bool backgrounds, const ColourTerminal& terminal);

// Whether pairs with background levels are used on this terminal when the mode wants them.
bool shows_backgrounds(bool wanted, const ColourTerminal& terminal);

// The largest difference between two colours (deltaE in OKLab) that the eye does not see: 0.02,
// the just noticeable difference CSS Color 4's gamut mapping takes for deltaE OK. A palette's
// 24-bit levels are about that far apart (0.017 to 0.026), so a shade between two levels is
// often within it of both.
inline constexpr double kUnseenColourDifference = 0.02;

// Whether `shown` draws `cell` as it should: the same glyph drawn the same way (pair or none,
// reverse video, dim or bold), each of its colours the level of `cell`'s shade or one within
// `threshold` of the shade's own colour (ColourPlan::shades).
bool looks_alike(const Cell& cell, const Cell& shown, const ColourPlan& plan, double threshold,
                 int x, int y);

// `next` turned into what to write over `shown` (nullptr: nothing known, as span_to_write) with
// no difference that shows: a cell that already shows as it should keeps what is shown, and is
// not written; a cell that is written takes the shades of the cell before it in its row where
// that looks alike, so that curses need not change colours between them. Every cell shows its
// shades' levels or colours within `threshold` of the shades' own, frame after frame. Only where
// the plan has background levels (the block modes): elsewhere a glyph's brightness goes with its
// colour, and the frame stays as it is.
void settle_frame(CellFrame& next, const CellFrame* shown, const ColourPlan& plan,
                  double threshold = kUnseenColourDifference);

}  // namespace donut
