// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "donut/asciicast.hpp"
#include "donut/output_file.hpp"
#include "donut/view/screen.hpp"

namespace donut::view {

// Throws InputError when the file size limit (ulimit -f) is too small for the memory file that
// each frame passes through on its way to the terminal: with --record, nothing could be drawn.
void check_room_for_recording();

// --record: every byte curses sends the terminal also goes, in order and timed, into an
// asciicast recording. curses writes straight to the descriptor of its output FILE (a FILE of
// our own, fopencookie, would never see the bytes), so for the session standard output is a
// memory file that curses writes into, and send() passes what it holds on to the terminal and
// the recording. Meanwhile standard error is the terminal: curses, when standard output is not
// one, keeps its terminal modes and reads the size there (the SVr3 rule). The descriptors are
// put back on destruction.
class RecordingTee {
 public:
  using Clock = std::chrono::steady_clock;

  // Before curses starts. Throws std::runtime_error (the terminal untouched) when the
  // descriptors cannot be set up.
  explicit RecordingTee(OutputFile& recording);
  RecordingTee(const RecordingTee&) = delete;
  RecordingTee& operator=(const RecordingTee&) = delete;
  ~RecordingTee();

  // Once curses knows the terminal's size: the recording's header.
  void start(TerminalSize size);
  // Sends what curses has written since the last call to the terminal, then to the recording.
  void send();
  // The terminal changed size (after what was sent before it).
  void resized(TerminalSize size);
  // The terminal itself, for bytes that must not wait (the crash handler's).
  int terminal_fd() const { return terminal_; }

 private:
  void put_back();

  OutputFile& recording_;
  std::optional<AsciicastWriter> writer_;
  int terminal_ = -1;      // standard output as it was: the terminal
  int error_output_ = -1;  // standard error as it was
  int sink_ = -1;          // the memory file standard output is meanwhile
  std::string bytes_;      // reused by send()
};

}  // namespace donut::view
