// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "donut/files/output_file.hpp"
#include "donut/input/actions.hpp"

namespace donut {

// What the interactive loop keeps besides the model and the screen, with every time given: the
// view passes the clock's readings in, the tests pass theirs.
using LoopClock = std::chrono::steady_clock;

// Frames drawn per second of spinning, over the last second or so. A gap (paused, suspended,
// the too-small screen) starts the count afresh rather than reading as a slow frame rate.
class FrameRateMeter {
 public:
  // `period`: the time between frames asked for (1 / --fps).
  explicit FrameRateMeter(LoopClock::duration period);

  // A frame drawn at `now`; `paused`: the picture stands still (no rate to tell).
  void count(LoopClock::time_point now, bool paused);
  double measured() const { return measured_; }  // 0 until a second has been counted

 private:
  LoopClock::duration longest_gap_;
  LoopClock::time_point since_;
  LoopClock::time_point last_;
  int frames_ = 0;
  double measured_ = 0.0;
};

// The status line's answers to keys, each for a while: the setting a key just changed, shown
// first, and a notice in words (a snapshot saved, why a key did nothing).
class KeyAnswers {
 public:
  static constexpr LoopClock::duration kShownFor = std::chrono::seconds(3);

  // What `reaction` asks the status line to show, from `now`.
  void take(const Reaction& reaction, LoopClock::time_point now);
  void say(std::string text, std::string_view short_text, LoopClock::time_point now);
  // Drops what has been shown for kShownFor by `now`.
  void expire(LoopClock::time_point now);
  // When the featured field or the notice, whichever goes first, is due to go; none when neither
  // is shown.
  std::optional<LoopClock::time_point> next_expiry() const;

  StatusField featured() const { return featured_; }
  std::string_view notice() const { return notice_; }
  std::string_view notice_short() const { return notice_short_; }  // empty: none

 private:
  StatusField featured_ = StatusField::None;
  LoopClock::time_point featured_until_;
  std::string notice_;
  std::string_view notice_short_;  // static text, for a line with no room for the notice
  LoopClock::time_point notice_until_;
};

// --frame-log: one line per frame drawn, the seconds since `start`. No path: nothing written.
class FrameLog {
 public:
  FrameLog(const std::string& path, LoopClock::time_point start);
  void record(LoopClock::time_point now);
  // Writes out the rest and closes the file; returns what went wrong, empty when every time
  // was written.
  std::string close();

 private:
  std::optional<OutputFile> file_;
  LoopClock::time_point start_;
};

}  // namespace donut
