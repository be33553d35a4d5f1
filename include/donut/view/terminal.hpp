// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "donut/files/output_file.hpp"
#include "donut/files/unique_fd.hpp"
#include "donut/input/input.hpp"
#include "donut/options/terminal_size.hpp"
#include "donut/view/screen.hpp"
#include "donut/view/signals.hpp"
#include "donut/view/terminal_environment.hpp"

struct screen;

namespace donut::view {

class RecordingTee;

// One curses session, RAII: the constructor enters full-screen mode, the destructor (on every
// path, exceptions included) leaves the terminal as it found it. With `mouse`, and where the
// terminal's terminfo entry says it has a mouse, the terminal reports presses, releases and
// drags (xterm's button-event tracking, in SGR form) while the session is in full-screen mode;
// bracketed paste is on then too, so that pasted text reads as no keys.
// With a recording (--record), everything curses sends the terminal goes into it too (see
// recording.hpp). However large a size the terminal claims, curses is given at most
// drawn_size() of it (terminal_size.hpp): its top-left part, the rest left blank.
class TerminalSession {
 public:
  using Clock = std::chrono::steady_clock;

  TerminalSession(SignalHandlers& signals, bool mouse, OutputFile* recording = nullptr);
  TerminalSession(const TerminalSession&) = delete;
  TerminalSession& operator=(const TerminalSession&) = delete;
  ~TerminalSession();

  // The size drawn in: the terminal's, up to drawn_size().
  TerminalSize size() const;
  // COLORTERM announced 24-bit colour, but no direct-colour terminfo entry goes with TERM here:
  // curses runs with TERM's own colours (256 or 8).
  bool direct_colour_missing() const { return direct_colour_missing_; }
  Screen& screen() { return screen_; }

  // Sleeps until input, a signal, the end of an unfinished escape sequence's wait, or
  // `deadline` (forever when empty). No busy loop. Returns false when only the deadline passed,
  // so there is nothing to read.
  bool wait(std::optional<Clock::time_point> deadline);

  // The next input event, without waiting. Empty when there is none, or when a read failed
  // (EBADF, EIO), its errno then in read_error(). Throws SystemError when a resize finds no
  // memory for the new size.
  std::optional<InputEvent> read_event();
  int read_error() const { return read_error_; }

  // Ctrl-Z: leave full-screen mode, stop, and come back repainted when continued.
  void suspend();
  // After SIGCONT (our own suspend, or a stop from outside): our tty modes back, all repainted.
  void resume_after_stop();
  // The next update repaints every cell (after a resize or Ctrl-L).
  void repaint_next_update();
  // "out of memory <doing> at 3000x3000 (drawn in 500x500); make the terminal smaller, ..."
  std::string out_of_memory(std::string_view doing, TerminalSize drawn) const;
  // After each frame is drawn: the first one commits the recording (it replaces the file that
  // --record named only now, when the run has surely started).
  void frame_drawn();
  // After kResized: the recording notes the new size, if it is new.
  void record_resize();
  // Leaves full-screen mode now, as the destructor would (which then does nothing).
  void end();
  // The errno of the first write to the terminal that failed (curses' own aside), or 0.
  int write_error() const { return write_error_; }
  // Keeps `error` (an errno, or 0 for none) as write_error() when it is the first.
  void note_write_error(int error);

 private:
  // curses started on the terminal type `name` (empty: TERM), at drawn_size(claimed_); throws
  // when it cannot be, saying why.
  void start_curses(const std::string& name);
  // When what the decoder holds unfinished is settled: a lone Esc after the escape delay. None
  // for a stalled sequence: only the next byte would continue it, and it is forgotten then.
  std::optional<Clock::time_point> pending_input_deadline() const;
  // Asks the terminal whether it takes synchronized updates (DECRQM); read_event() takes the
  // answer to the screen, whenever it comes, and never hands it on.
  void ask_for_synchronized_updates();
  // Mouse reports (where the session has them) and bracketed paste, on or off.
  void switch_input_modes(bool on);
  // The terminal curses draws on (a copy of standard output, or what it was before a recording's
  // tee).
  int terminal_fd() const;
  // After a SIGWINCH (before getch() sees it): curses resized to the terminal's new size, up to
  // drawn_size(). Throws SystemError when there is no memory for it.
  void follow_terminal_size();
  // curses sets its scroll region over the rows it was told: where the terminal has others (it
  // claims more than drawn_size(), or reports no size and LINES said), all of its rows scroll
  // again. Before endwin(), which leaves the alternate screen: setting the region moves the
  // cursor home.
  void restore_scroll_region();
  // Its bytes, empty where curses was told the terminal's rows.
  std::string scroll_region_reset() const;
  // What the crash handler sends the terminal, for its state now.
  std::string crash_restore_sequence() const;
  // Hands what curses wrote to the terminal (and the recording); without one, curses has.
  void send_output();
  // Back to the terminal as it was: normal screen and cursor, no mouse reports or bracketed
  // paste, tty modes.
  void leave_full_screen();

  SignalHandlers& signals_;
  // Before everything else and after it: the flags come back on every way out, throws included.
  BlockingTerminal blocking_;
  // Standard output's terminal, kept for the crash handler: while curses writes a frame, the
  // screen points standard output at a memory file (Screen::update).
  UniqueFd terminal_copy_;
  OutputFile* recording_ = nullptr;  // --record's file, or none
  bool first_frame_drawn_ = false;
  std::unique_ptr<RecordingTee> tee_;  // before curses starts, after it ends
  struct screen* curses_ = nullptr;
  TerminalSize claimed_;        // the terminal's size as it says (or LINES and COLUMNS); 0 unknown
  TerminalSize recorded_size_;  // the recording's last
  Screen screen_;
  bool mouse_ = false;  // the terminal reports the mouse while in full-screen mode
  bool direct_colour_missing_ = false;
  InputDecoder decoder_;
  Clock::duration escape_delay_{};
  Clock::time_point last_byte_;  // when the decoder was last fed
  int read_error_ = 0;
  int write_error_ = 0;
};

}  // namespace donut::view
