// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string_view>

#include "donut/frame/cell_frame.hpp"
#include "donut/input/keys.hpp"
#include "donut/options/terminal_size.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/ui/status_line.hpp"
#include "donut/view/colours.hpp"

namespace donut::view {

// Below this the donut is not drawn; a short message is shown instead (--size refuses less).
inline constexpr TerminalSize kSmallestPicture{kMinFrameWidth, kMinFrameHeight};

// The screen as donut-tui draws it, and what drawing takes: the picture's colour pairs, a row of
// curses cells reused every frame, the help's lines. The terminal session owns one.
class Screen {
 public:
  Screen();
  Screen(const Screen&) = delete;
  Screen& operator=(const Screen&) = delete;
  ~Screen();

  // On every entry into curses mode: what this terminal has.
  void start();
  // The next frame is written whole, not only where it differs from the last one.
  void rewrite_all() { shown_.valid = false; }
  TerminalColours& colours() { return colours_; }
  const TerminalColours& colours() const { return colours_; }

  // Puts one finished frame on the screen: the picture (its shades through the palette in use),
  // the status line on the bottom row (its start emphasised as it says), and the help box on top
  // when the view shows it. One doupdate; curses sends only what changed. Where the terminal
  // says it takes synchronized updates (terminfo's Sync, or its answer to DECRQM), the update
  // is wrapped in DEC private mode 2026, so that the terminal shows it whole or not at all.
  // Returns 0 or the errno that stopped a marker's write.
  int draw(const CellFrame& frame, const StatusLine& status_line, const ViewState& view);
  bool synchronized() const { return synchronized_; }
  // The terminal's answer to whether it takes synchronized updates (DECRQM): when it does, they
  // are used whatever terminfo says, from the next frame on and after every start().
  void take_synchronized_updates(bool taken);
  // "too small" and "q quits" in the middle; a notice (a key's answer), when there is one, on
  // the bottom row, in its short form when the whole does not fit.
  void draw_too_small(TerminalSize size, std::string_view notice = {},
                      std::string_view short_notice = {});

 private:
  struct Scratch;  // curses' cell type stays out of this header

  void put_cells(const CellFrame& frame, int row, int first, int end);
  // curses' update of the screen, sent in one write().
  int update();
  void draw_help_box(int columns, int rows, int page);

  TerminalColours colours_;
  bool synchronized_ = false;
  bool answered_synchronized_ = false;  // the terminal said it takes synchronized updates
  std::unique_ptr<Scratch> scratch_;
  // What the screen shows, to write only the cells that change: the last frame and what else
  // decided how it looks. Anything else changed, and every row is written again.
  struct Shown {
    bool valid = false;
    CellFrame frame;
    unsigned colours = 0;
    bool help = false;
    int help_page = 0;
    int columns = 0;
    int rows = 0;
  } shown_;
};

}  // namespace donut::view
