// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "donut/files/output_file.hpp"

namespace donut {

// asciinema's asciicast v2 format: a header object on the first line, then one event a line,
// [seconds, "o", text] for what the terminal was sent, [seconds, "r", "WxH"] for a resize.
struct AsciicastHeader {
  int width = 0;  // the terminal's, at the start
  int height = 0;
  std::int64_t timestamp = 0;  // the start, in seconds since the epoch
  std::string term;            // TERM
};

// The bytes a recording keeps of what the terminal was sent: all but the switches of the
// terminal's input modes in DECSET and DECRST sequences (CSI ? Pm h, CSI ? Pm l): mouse reports
// (9, 1000 to 1006, 1015, 1016), focus reports (1004) and bracketed paste (2004). They change
// what the viewer's terminal sends, not what it shows, and a replay stopped half-way would leave
// them on. A sequence that switches other modes too keeps those. A sequence cut off at the end
// of `bytes` waits in `carried` for the bytes that follow.
std::string without_input_modes(std::string_view bytes, std::string& carried);

// Room for an event's time as format_event_time() writes it.
inline constexpr std::size_t kEventTimeSize = 32;
// An event's time, `nanoseconds` from the start (not negative), in seconds to the microsecond:
// "12.345678". Returns the length written. Async-signal-safe: the crash handler's last event.
std::size_t format_event_time(std::int64_t nanoseconds,
                              std::span<char, kEventTimeSize> out) noexcept;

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
  // The recording's end where the file size limit stopped it (the file's out_of_room()): an "o"
  // event of `restore`, the bytes that put the terminal back, in the room the file kept, so
  // that a replay leaves the viewer's terminal as it was. Nothing where the file was not stopped
  // (the last output had them).
  void finish(Clock::time_point at, std::string_view restore);

  Clock::time_point start() const { return start_; }
  // An "o" event of `bytes` but its start ("[" and the time): what a line written where
  // nothing may be allocated (the crash handler) puts after the time.
  static std::string output_event_tail(std::string_view bytes);

 private:
  void event(Clock::time_point at, std::string_view code, const std::string& data);
  std::string event_line(Clock::time_point at, std::string_view code,
                         const std::string& data) const;
  // An event's line after its start ("[" and the time).
  static std::string event_tail(std::string_view code, std::string_view data);

  OutputFile& file_;
  Clock::time_point start_;
  std::string carried_;           // the start of a character the last output cut off
  std::string carried_sequence_;  // the start of a mode switch the last output cut off
};

}  // namespace donut
