// SPDX-License-Identifier: MIT
#include "donut/ui/controller.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir.hpp"

namespace donut {
namespace {

using namespace std::chrono_literals;

// Any reading of the clock will do; an hour in, so that no gap reaches back before it.
const LoopClock::time_point kStart = LoopClock::time_point{} + 1h;

TEST(FrameRateMeter, CountsTheFramesOfTheLastSecond) {
  FrameRateMeter meter(10ms);
  for (int frame = 0; frame < 100; ++frame) {
    meter.count(kStart + frame * 10ms, false);
    EXPECT_EQ(meter.measured(), 0.0) << "not yet a second: " << frame;
  }
  meter.count(kStart + 1s, false);
  EXPECT_DOUBLE_EQ(meter.measured(), 100.0);
  // At half the rate the next second says so, once it is over; until then the last one stands.
  for (int frame = 1; frame <= 50; ++frame) {
    meter.count(kStart + 1s + frame * 20ms, false);
    EXPECT_DOUBLE_EQ(meter.measured(), 100.0) << frame;
  }
  meter.count(kStart + 2s + 20ms, false);
  EXPECT_DOUBLE_EQ(meter.measured(), 50.0);
}

TEST(FrameRateMeter, AGapOrAPauseStartsAfresh) {
  FrameRateMeter meter(10ms);
  for (int frame = 0; frame <= 100; ++frame) {
    meter.count(kStart + frame * 10ms, false);
  }
  ASSERT_GT(meter.measured(), 0.0);
  meter.count(kStart + 1s + 10ms, true);
  EXPECT_EQ(meter.measured(), 0.0) << "paused: no rate";

  // 600 ms without a frame (a suspend, say) is longer than the longest gap (500 ms here): the
  // frames after it are counted afresh, not read as a slow rate.
  FrameRateMeter gapped(10ms);
  for (int frame = 0; frame <= 100; ++frame) {
    gapped.count(kStart + frame * 10ms, false);
  }
  const auto after_gap = kStart + 1s + 600ms;
  gapped.count(after_gap, false);
  EXPECT_EQ(gapped.measured(), 0.0);
  for (int frame = 1; frame <= 100; ++frame) {
    gapped.count(after_gap + frame * 10ms, false);
  }
  EXPECT_DOUBLE_EQ(gapped.measured(), 100.0);
}

TEST(FrameRateMeter, TheLongestGapFollowsASlowFrameRate) {
  FrameRateMeter meter(400ms);  // 2.5 fps: three periods (1.2 s) are no gap
  meter.count(kStart, false);
  meter.count(kStart + 1200ms, false);
  EXPECT_DOUBLE_EQ(meter.measured(), 1.0 / 1.2);
}

TEST(KeyAnswers, TheFeaturedFieldGoesAfterItsTime) {
  KeyAnswers answers;
  EXPECT_EQ(answers.next_expiry(), std::nullopt);
  answers.take(Reaction::featuring(StatusField::Radius), kStart);
  EXPECT_EQ(answers.featured(), StatusField::Radius);
  EXPECT_EQ(answers.next_expiry(), kStart + KeyAnswers::kShownFor);
  EXPECT_TRUE(answers.notice().empty());
  answers.expire(kStart + KeyAnswers::kShownFor - 1ns);
  EXPECT_EQ(answers.featured(), StatusField::Radius);
  // Another key later keeps it longer; a reaction with no field leaves it.
  answers.take(Reaction::featuring(StatusField::Mode), kStart + 1s);
  answers.take(Reaction{}, kStart + 2s);
  EXPECT_EQ(answers.featured(), StatusField::Mode);
  answers.expire(kStart + KeyAnswers::kShownFor);
  EXPECT_EQ(answers.featured(), StatusField::Mode);
  answers.expire(kStart + 1s + KeyAnswers::kShownFor);
  EXPECT_EQ(answers.featured(), StatusField::None);
  EXPECT_EQ(answers.next_expiry(), std::nullopt);
}

TEST(KeyAnswers, TheNoticeGoesAfterItsTimeAndTheFirstToGoIsNext) {
  KeyAnswers answers;
  answers.take(Reaction::featuring(StatusField::Ramp), kStart);
  Reaction reaction = Reaction::featuring(StatusField::Ramp);
  reaction.notice = {"the other ramps need a UTF-8 locale", "ramps need UTF-8"};
  answers.take(reaction, kStart + 1s);
  EXPECT_EQ(answers.notice(), "the other ramps need a UTF-8 locale");
  EXPECT_EQ(answers.notice_short(), "ramps need UTF-8");
  answers.say("saved donut-1.txt", {}, kStart + 500ms);
  EXPECT_EQ(answers.notice(), "saved donut-1.txt") << "the latest notice is shown";
  EXPECT_TRUE(answers.notice_short().empty());
  EXPECT_EQ(answers.next_expiry(), kStart + 500ms + KeyAnswers::kShownFor);
  answers.expire(kStart + 500ms + KeyAnswers::kShownFor);
  EXPECT_TRUE(answers.notice().empty());
  EXPECT_EQ(answers.featured(), StatusField::Ramp);
  EXPECT_EQ(answers.next_expiry(), kStart + 1s + KeyAnswers::kShownFor);
}

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FrameLog, OneLinePerFrameInSecondsSinceTheStart) {
  const testing::TempDir dir;
  const std::filesystem::path path = dir.path() / "frames.log";
  FrameLog log(path.string(), kStart);
  log.record(kStart + 500ms);
  log.record(kStart + 1250ms);
  log.record(kStart + 1h + 1us);
  EXPECT_EQ(log.close(), "");
  EXPECT_EQ(contents(path), "0.500000\n1.250000\n3600.000001\n");
}

TEST(FrameLog, WithoutAPathNothingIsWritten) {
  FrameLog log("", kStart);
  log.record(kStart + 1s);
  EXPECT_EQ(log.close(), "");
}

}  // namespace
}  // namespace donut
