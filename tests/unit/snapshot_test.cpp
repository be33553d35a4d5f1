// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "donut/app/headless.hpp"
#include "donut/colour/palette.hpp"
#include "donut/frame/ansi_frame.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/frame/snapshot.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/scene/model.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The local time 2026-05-12 14:30:05, whatever TZ says.
std::time_t at_half_past_two() {
  std::tm local{};
  local.tm_year = 2026 - 1900;
  local.tm_mon = 4;
  local.tm_mday = 12;
  local.tm_hour = 14;
  local.tm_min = 30;
  local.tm_sec = 5;
  local.tm_isdst = -1;
  return std::mktime(&local);
}

struct Drawn {
  Options options;
  Model model;
  FrameRenderer renderer;
  const CellFrame& frame;
  explicit Drawn(Options with)
      : options(std::move(with)),
        model(options.start, {options.width, options.height, options.cell_aspect}, options.fps),
        frame(renderer.render(model, built_in_ramp(), options.start.palette != kPaletteOff)) {}
};

Options paused_at(int width, int height) {
  Options options;
  options.run = kRunDump;
  options.width = width;
  options.height = height;
  options.start.paused = true;
  options.start.angles = {0.9, 0.3, 0.4};
  return options;
}

std::string dump_of(const Options& options) {
  std::ostringstream out;
  run_dump(options, RampLibrary({built_in_ramp()}), out);
  return out.str();
}

TEST(Snapshot, TheTextIsWhatDumpWritesForTheSameFrame) {
  const TempDir dir;
  const Drawn drawn(paused_at(60, 20));
  const SnapshotSaved saved = save_snapshot(drawn.frame, RenderMode::Text, kPaletteOff,
                                            ColourDepth::Indexed, dir.path(), at_half_past_two());
  EXPECT_EQ(saved.notice, "saved donut-20260512-143005.txt and .png");
  EXPECT_EQ(saved.text_file, dir.path() / "donut-20260512-143005.txt");
  EXPECT_EQ(contents(saved.text_file), dump_of(drawn.options));
  EXPECT_FALSE(fs::exists(dir.path() / "donut-20260512-143005.ans")) << "no colour, no .ans";
}

TEST(Snapshot, WithColourTheAnsFileIsWhatDumpColourWrites) {
  const TempDir dir;
  Options options = paused_at(60, 20);
  options.start.palette = find_palette("amber");
  const Drawn drawn(options);
  const SnapshotSaved saved = save_snapshot(drawn.frame, RenderMode::Text, options.start.palette,
                                            ColourDepth::Indexed, dir.path(), at_half_past_two());
  EXPECT_EQ(saved.notice, "saved donut-20260512-143005.txt, .ans and .png");
  const std::string ansi = contents(dir.path() / "donut-20260512-143005.ans");
  EXPECT_EQ(ansi, dump_of(options));
  EXPECT_NE(ansi.find(";38;5;"), std::string::npos) << "in 256 colours";
  EXPECT_EQ(contents(saved.text_file), drawn.frame.to_text());
}

TEST(Snapshot, In24BitColourTheAnsFileIsWhatDumpWritesUnderColorterm) {
  const TempDir dir;
  Options options = paused_at(60, 20);
  options.start.palette = find_palette("ice");
  options.dump_depth = ColourDepth::Direct;
  const Drawn drawn(options);
  save_snapshot(drawn.frame, RenderMode::Text, options.start.palette, ColourDepth::Direct,
                dir.path(), at_half_past_two());
  const std::string ansi = contents(dir.path() / "donut-20260512-143005.ans");
  EXPECT_EQ(ansi, dump_of(options));
  EXPECT_NE(ansi.find(";38;2;"), std::string::npos) << "in 24-bit colour";
  EXPECT_EQ(ansi.find(";38;5;"), std::string::npos);
}

TEST(Snapshot, ATakenNameGetsANumberAndNothingIsOverwritten) {
  const TempDir dir;
  const Drawn drawn(paused_at(40, 12));
  dir.write("donut-20260512-143005.txt", "mine");
  dir.write("donut-20260512-143005-1.ans", "mine too");
  const SnapshotSaved saved = save_snapshot(drawn.frame, RenderMode::Text, find_palette("ice"),
                                            ColourDepth::Indexed, dir.path(), at_half_past_two());
  EXPECT_EQ(saved.notice, "saved donut-20260512-143005-2.txt, .ans and .png");
  EXPECT_EQ(contents(dir.path() / "donut-20260512-143005.txt"), "mine");
  EXPECT_EQ(contents(dir.path() / "donut-20260512-143005-1.ans"), "mine too");
  EXPECT_FALSE(fs::exists(dir.path() / "donut-20260512-143005-1.txt")) << "its .ans was taken";
  EXPECT_TRUE(fs::exists(dir.path() / "donut-20260512-143005-2.ans"));
}

TEST(Snapshot, ADirectoryItCannotWriteToIsSaidNotThrown) {
  const TempDir dir;
  const Drawn drawn(paused_at(40, 12));
  const SnapshotSaved gone =
      save_snapshot(drawn.frame, RenderMode::Text, kPaletteOff, ColourDepth::Indexed,
                    dir.path() / "gone", at_half_past_two());
  EXPECT_EQ(gone.notice,
            "cannot save in '" + (dir.path() / "gone").string() + "': No such file or directory");
  EXPECT_TRUE(gone.text_file.empty());
  const SnapshotSaved proc = save_snapshot(drawn.frame, RenderMode::Text, kPaletteOff,
                                           ColourDepth::Indexed, "/proc/self", at_half_past_two());
  EXPECT_EQ(proc.notice.rfind("cannot save in '/proc/self': ", 0), 0U) << proc.notice;
}

// A file that cannot be written in full (here: past the file size limit) is not left behind.
TEST(Snapshot, AFileWrittenInPartIsRemoved) {
  const TempDir dir;
  const Drawn drawn(paused_at(40, 12));
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = before;
  small.rlim_cur = 100;  // the frame is 492 bytes
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const SnapshotSaved saved = save_snapshot(drawn.frame, RenderMode::Text, kPaletteOff,
                                            ColourDepth::Indexed, dir.path(), at_half_past_two());
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(saved.notice, "cannot save in '" + dir.path().string() + "': File too large");
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace donut
