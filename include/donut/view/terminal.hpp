// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include "donut/input.hpp"
#include "donut/output_file.hpp"
#include "donut/view/screen.hpp"
#include "donut/view/signals.hpp"

struct screen;

namespace donut::view {

class RecordingTee;

// Refuses, with an InputError saying what to do, when stdin/stdout are not terminals, TERM
// cannot drive a full-screen program or ESCDELAY is not a number of milliseconds. Runs before
// anything touches the terminal or creates a file.
void check_terminal_usable();

// One curses session, RAII: the constructor enters full-screen mode, the destructor (on every
// path, exceptions included) leaves the terminal as it found it. With `mouse`, and where the
// terminal's terminfo entry says it has a mouse, the terminal reports presses, releases and
// drags (xterm's button-event tracking, in SGR form) while the session is in full-screen mode.
// With a recording (--record), everything curses sends the terminal goes into it too (see
// recording.hpp).
class TerminalSession {
 public:
  using Clock = std::chrono::steady_clock;

  TerminalSession(SignalHandlers& signals, bool mouse, OutputFile* recording = nullptr);
  TerminalSession(const TerminalSession&) = delete;
  TerminalSession& operator=(const TerminalSession&) = delete;
  ~TerminalSession();

  TerminalSize size() const;
  Screen& screen() { return screen_; }

  // Sleeps until input, a signal, the end of an unfinished escape sequence's wait, or
  // `deadline` (forever when empty). No busy loop. Returns false when only the deadline passed,
  // so there is nothing to read.
  bool wait(std::optional<Clock::time_point> deadline);

  // The next input event, without waiting. Empty when there is none, or when a read failed
  // (EBADF, EIO), its errno then in read_error().
  std::optional<InputEvent> read_event();
  int read_error() const { return read_error_; }

  // Ctrl-Z: leave full-screen mode, stop, and come back repainted when continued.
  void suspend();
  // After SIGCONT (our own suspend, or a stop from outside): our tty modes back, all repainted.
  void resume_after_stop();
  // The next update repaints every cell (after a resize or Ctrl-L).
  void repaint_next_update();
  // After kResized: the recording notes the new size.
  void record_resize();

 private:
  // When what the decoder holds unfinished is settled: a lone Esc after the escape delay.
  std::optional<Clock::time_point> pending_input_deadline() const;
  void report_mouse(bool on) const;
  // Hands what curses wrote to the terminal (and the recording); without one, curses has.
  void send_output();
  // Back to the terminal as it was: normal screen and cursor, no mouse reports, tty modes.
  void leave_full_screen();

  SignalHandlers& signals_;
  std::unique_ptr<RecordingTee> tee_;  // before curses starts, after it ends
  struct screen* curses_ = nullptr;
  Screen screen_;
  bool mouse_ = false;  // the terminal reports the mouse while in full-screen mode
  InputDecoder decoder_;
  Clock::duration escape_delay_{};
  Clock::time_point last_byte_;  // when the decoder was last fed
  int read_error_ = 0;
};

}  // namespace donut::view
