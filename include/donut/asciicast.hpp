// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "donut/output_file.hpp"

namespace donut {

// asciinema's asciicast v2 format: a header object on the first line, then one event a line,
// [seconds, "o", text] for what the terminal was sent, [seconds, "r", "WxH"] for a resize.
struct AsciicastHeader {
  int width = 0;  // the terminal's, at the start
  int height = 0;
  std::int64_t timestamp = 0;  // the start, in seconds since the epoch
  std::string term;            // TERM
};

// Writes a recording into `file`, each line flushed as it is written, so that a recording cut
// off (a signal, a crash) is valid up to its last event.
class AsciicastWriter {
 public:
  using Clock = std::chrono::steady_clock;

  // Writes the header; event times count from `start`.
  AsciicastWriter(OutputFile& file, const AsciicastHeader& header, Clock::time_point start);

  // Bytes the terminal was sent, as one "o" event. They are UTF-8, as curses sends them in a
  // UTF-8 locale: a character cut off at the end waits for the next bytes; bytes that are not
  // UTF-8 (another locale's) become U+FFFD, as asciinema's own recorder has them.
  void output(Clock::time_point at, std::string_view bytes);
  void resize(Clock::time_point at, int width, int height);

 private:
  void event(Clock::time_point at, std::string_view code, const std::string& data);

  OutputFile& file_;
  Clock::time_point start_;
  std::string carried_;  // the start of a character the last output cut off
};

}  // namespace donut
