// SPDX-License-Identifier: MIT
#include "donut/ui/controller.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <utility>

namespace donut {

FrameRateMeter::FrameRateMeter(LoopClock::duration period)
    : longest_gap_(std::max<LoopClock::duration>(std::chrono::milliseconds(500), 3 * period)) {}

void FrameRateMeter::count(LoopClock::time_point now, bool paused) {
  const bool gap = now - last_ > longest_gap_;
  last_ = now;
  if (paused || gap) {
    frames_ = 0;
    measured_ = 0.0;
  }
  if (paused) {
    return;
  }
  if (frames_ == 0) {
    since_ = now;
  }
  ++frames_;
  const double elapsed = std::chrono::duration<double>(now - since_).count();
  if (elapsed >= 1.0) {
    measured_ = (frames_ - 1) / elapsed;
    frames_ = 0;
  }
}

void KeyAnswers::take(const Reaction& reaction, LoopClock::time_point now) {
  if (!reaction.notice.text.empty()) {
    say(std::string(reaction.notice.text), reaction.notice.short_text, now);
  }
  if (reaction.featured != StatusField::None) {
    featured_ = reaction.featured;
    featured_until_ = now + kShownFor;
  }
}

void KeyAnswers::say(std::string text, std::string_view short_text, LoopClock::time_point now) {
  notice_ = std::move(text);
  notice_short_ = short_text;
  notice_until_ = now + kShownFor;
}

void KeyAnswers::expire(LoopClock::time_point now) {
  if (featured_ != StatusField::None && now >= featured_until_) {
    featured_ = StatusField::None;
  }
  if (!notice_.empty() && now >= notice_until_) {
    notice_.clear();
    notice_short_ = {};
  }
}

std::optional<LoopClock::time_point> KeyAnswers::next_expiry() const {
  std::optional<LoopClock::time_point> due;
  if (featured_ != StatusField::None) {
    due = featured_until_;
  }
  if (!notice_.empty() && (!due || notice_until_ < *due)) {
    due = notice_until_;
  }
  return due;
}

FrameLog::FrameLog(const std::string& path, LoopClock::time_point start) : start_(start) {
  if (!path.empty()) {
    file_.emplace(path, "--frame-log", "the frame times");
  }
}

void FrameLog::record(LoopClock::time_point now) {
  if (file_) {
    std::array<char, 32> line{};
    std::snprintf(line.data(), line.size(), "%.6f\n",
                  std::chrono::duration<double>(now - start_).count());
    file_->write(line.data());
  }
}

std::string FrameLog::close() {
  return file_ ? file_->close("the frame times were not all written") : std::string();
}

}  // namespace donut
