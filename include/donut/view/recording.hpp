// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "donut/files/asciicast.hpp"
#include "donut/files/output_file.hpp"
#include "donut/files/unique_fd.hpp"
#include "donut/view/screen.hpp"

namespace donut::view {

// Throws InputError when the file size limit (ulimit -f) is too small for a recording's first
// frames. (The limit never touches the screen: frames pass through a pipe, not a file.)
void check_room_for_recording();

// --record: every byte curses sends the terminal also goes, in order and timed, into an
// asciicast recording. curses writes straight to the descriptor of its output FILE (a FILE of
// our own, fopencookie, would never see the bytes), so for the session standard output is a
// pipe that curses writes into, a thread of the tee's own takes from as it fills (a frame of
// any size goes through, and no file size limit applies to a pipe), and send() passes what
// came on to the terminal, every byte of it whatever mode the terminal is in, and then to the
// recording. Meanwhile standard error is the terminal: curses, when standard output is not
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
  // The last bytes out, then, where the file size limit stopped the recording, `restore` as its
  // last event (see AsciicastWriter::finish).
  void send_last(std::string_view restore);
  // The terminal changed size (after what was sent before it).
  void resized(TerminalSize size);
  // The terminal itself, for bytes that must not wait (the crash handler's).
  int terminal_fd() const { return terminal_.get(); }
  // The errno of the first write to the terminal that failed, or 0.
  int write_error() const { return write_error_; }
  const std::optional<AsciicastWriter>& writer() const { return writer_; }

 private:
  void put_back();
  // The drain thread: takes what comes through the pipe until its input closes.
  void drain();
  // Reads what the pipe holds into drained_, mutex_ held; false once its input is closed.
  bool take_available();

  OutputFile& recording_;
  std::optional<AsciicastWriter> writer_;
  UniqueFd terminal_;      // standard output as it was: the terminal
  UniqueFd error_output_;  // standard error as it was
  UniqueFd pipe_;          // what standard output, meanwhile, writes into
  std::thread drain_;
  std::mutex mutex_;
  std::string drained_;      // taken from the pipe, not sent yet; mutex_
  std::vector<char> chunk_;  // one read's bytes; mutex_
  std::string bytes_;        // reused by send()
  int write_error_ = 0;
};

}  // namespace donut::view
