// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

#include "donut/input/keys.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/scene/model.hpp"

namespace donut {

struct StatusExtras {
  double measured_fps = 0.0;  // 0 when unknown
  bool still = false;         // every rate is 0: no frame rate to tell, the line says "still"
  StatusField featured = StatusField::None;
  bool colour_unavailable = false;  // the terminal cannot show the palette
  bool help_shown = false;          // the help is open: no "? help" hint
  int ramp_name_width = 0;          // the longest ramp name there is (see longest_ramp_name)
  int colour_levels = 0;  // fewer levels than the palette has (too few colour pairs): how many
  // COLORTERM announced 24-bit colour but this terminal has no direct-colour terminfo entry
  // (Debian: ncurses-term): the colours shown instead, 256 or 8; 0 when nothing fell back.
  int direct_colour_fallback = 0;
  std::string_view mode_unavailable;  // a mode asked for that the locale cannot show
  std::string_view locale_note;       // and why, when a locale asked for is missing
  std::string_view look;    // the look worn while every field it sets is still its (looks.hpp)
  std::string_view notice;  // a message for a while: a snapshot saved, or why not
  std::string_view notice_short;  // the notice in fewer words, for a line too short for it
};

// The line, and how much of its start to emphasise (PAUSED).
struct StatusLine {
  std::string text;
  int emphasised = 0;  // bytes from the start
  void clear() {
    text.clear();
    emphasised = 0;
  }
};

// The status line, left to right: PAUSED, the rates in rad/s (labelled by their keys x, y, z),
// R, mode, ramp, projection, light, density (when not 1), colour (when on), the sample counts,
// the look (while one is worn) and the frame rate, with the help hint at the right end. Each field
// has a slot as wide as its widest usual value (numbers padded, names to the longest one), and a
// field that is off (PAUSED while running, the density at 1, colour off, the frame rate while
// paused, the hint while the help is open) leaves its slot blank, so that changing a setting moves
// no other field. When `width` columns are too few, slots give way from the right end (the hint
// stays to the last but R and the rates); a blank PAUSED slot gives way after R. Exceptions, kept
// longer: a notice (after PAUSED, before everything else; just before the hint on the line), the
// featured field, a measured rate below the target (until R goes), and a mode or a palette the
// terminal cannot show, a palette with fewer levels than it has, or 24-bit colour announced
// (COLORTERM) but shown in 256 or 8 colours for want of a direct-colour terminfo entry (until the
// hint goes). R and the rates at their limits read min / max, the density at the sample limit
// `max`. Writes into `line`, reusing its storage, so that drawing a frame does not allocate.
void compose_status_line(const Model& model, std::string_view ramp_name, int width,
                         const StatusExtras& extras, StatusLine& line);

std::string status_line(const Model& model, std::string_view ramp_name, int width,
                        const StatusExtras& extras = {});

// For StatusExtras::ramp_name_width: the ramp field is as wide as its longest name, so that Tab
// moves nothing.
int longest_ramp_name(const RampLibrary& ramps);

}  // namespace donut
