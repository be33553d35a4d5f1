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

// Standard input and the terminal's output in blocking mode: another program may have left the
// terminal O_NONBLOCK (its open file, flags and all, is shared), and curses' writes would then
// fail. take() notes the flags as they are (unless it holds them already: a stop from outside
// never gave them back) and clears O_NONBLOCK; put_back() restores them, once. Constructed, it
// takes standard output's; destroyed, it puts them back.
class BlockingTerminal {
 public:
  BlockingTerminal();
  BlockingTerminal(const BlockingTerminal&) = delete;
  BlockingTerminal& operator=(const BlockingTerminal&) = delete;
  ~BlockingTerminal();

  void take(int output_fd);
  void put_back(int output_fd);
  int input_flags() const { return input_flags_; }
  int output_flags() const { return output_flags_; }

 private:
  int input_flags_ = -1;  // -1: not known, left alone
  int output_flags_ = -1;
  bool taken_ = false;  // between take() and put_back()
};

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
  // After each frame is drawn: the first one commits the recording (it replaces the file that
  // --record named only now, when the run has surely started).
  void frame_drawn();
  // After kResized: the recording notes the new size.
  void record_resize();
  // Leaves full-screen mode now, as the destructor would (which then does nothing).
  void end();
  // The errno of the first write to the terminal that failed (curses' own aside), or 0.
  int write_error() const { return write_error_; }

 private:
  // When what the decoder holds unfinished is settled: a lone Esc after the escape delay.
  std::optional<Clock::time_point> pending_input_deadline() const;
  void report_mouse(bool on);
  // Hands what curses wrote to the terminal (and the recording); without one, curses has.
  void send_output();
  // Back to the terminal as it was: normal screen and cursor, no mouse reports, tty modes.
  void leave_full_screen();
  void note_write_error(int error);
  // Where the terminal's output goes: standard output, or the recording tee's copy of it.
  int terminal_output() const;

  SignalHandlers& signals_;
  // Before everything else and after it: the flags come back on every way out, throws included.
  BlockingTerminal blocking_;
  OutputFile* recording_ = nullptr;  // --record's file, or none
  bool first_frame_drawn_ = false;
  std::unique_ptr<RecordingTee> tee_;  // before curses starts, after it ends
  struct screen* curses_ = nullptr;
  Screen screen_;
  bool mouse_ = false;  // the terminal reports the mouse while in full-screen mode
  InputDecoder decoder_;
  Clock::duration escape_delay_{};
  Clock::time_point last_byte_;  // when the decoder was last fed
  int read_error_ = 0;
  int write_error_ = 0;
};

}  // namespace donut::view
