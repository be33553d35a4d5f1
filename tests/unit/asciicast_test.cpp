// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "as_nobody.hpp"
#include "donut/files/asciicast.hpp"
#include "donut/files/output_file.hpp"
#include "donut/text/input_error.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

std::string contents_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A recording into a temporary directory, started now.
struct Recording {
  TempDir dir;
  fs::path path = dir.path() / "a.cast";
  OutputFile file{path.string(), "--record", "the recording"};
  Clock::time_point start = Clock::now();
  AsciicastWriter writer{file, {80, 24, 0, "screen"}, start};
  std::vector<std::string> lines() const { return lines_of(path); }
};

TEST(Asciicast, TheHeaderSaysTheSizeTheTimeAndTerm) {
  const TempDir dir;
  OutputFile file((dir.path() / "a.cast").string(), "--record", "the recording");
  const AsciicastWriter writer(file, {120, 40, 1700000000, "xterm-256color"}, Clock::now());
  const std::vector<std::string> lines = lines_of(dir.path() / "a.cast");
  ASSERT_EQ(lines.size(), 1U) << "written at once, before any event";
  const Json header = Json::parse(lines[0]);
  EXPECT_EQ(header["version"], 2);
  EXPECT_EQ(header["width"], 120);
  EXPECT_EQ(header["height"], 40);
  EXPECT_EQ(header["timestamp"], 1700000000);
  EXPECT_EQ(header["env"]["TERM"], "xterm-256color");
}

// Each event is on the file as soon as it is written: a run cut off leaves them all.
TEST(Asciicast, EventsAreTimedFromTheStartAndOnTheFileAtOnce) {
  Recording cast;
  cast.writer.output(cast.start + std::chrono::microseconds(1500),
                     "\x1b[?1049h\x1b[Hhello \"x\"\r\n");
  cast.writer.resize(cast.start + std::chrono::seconds(2), 100, 30);
  cast.writer.output(cast.start + std::chrono::milliseconds(2500), "");  // nothing: no event
  const std::vector<std::string> lines = cast.lines();
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_EQ(Json::parse(lines[1]),
            Json::parse(R"([0.0015, "o", "\u001b[?1049h\u001b[Hhello \"x\"\r\n"])"));
  EXPECT_EQ(Json::parse(lines[2]), Json::parse(R"([2.0, "r", "100x30"])"));
  // Times written as the crash handler's last event has them (format_event_time).
  EXPECT_TRUE(lines[1].starts_with("[0.001500,")) << lines[1];
  EXPECT_TRUE(lines[2].starts_with("[2.000000,")) << lines[2];
  EXPECT_EQ(cast.file.close("lost"), "");
}

// curses may end one write in the middle of a character; asciicast events are whole UTF-8.
TEST(Asciicast, ACharacterCutOffWaitsForItsRestAndBadBytesBecomeReplacements) {
  Recording cast;
  // U+2591 (three bytes) cut after its second byte, then an 0xff that no UTF-8 has.
  cast.writer.output(cast.start, "a\xe2\x96");
  cast.writer.output(cast.start,
                     "\x91"
                     "b");
  cast.writer.output(cast.start,
                     "c\xff"
                     "d");
  const std::vector<std::string> lines = cast.lines();
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(Json::parse(lines[1])[2], "a");
  EXPECT_EQ(Json::parse(lines[2])[2],
            "\xe2\x96\x91"
            "b");
  EXPECT_EQ(Json::parse(lines[3])[2], std::string("c\xef\xbf\xbd") + "d");  // U+FFFD
}

TEST(OutputFile, RefusesWhatIsNotARegularFileAndSaysWhy) {
  const TempDir dir;
  const auto refusal = [](const std::string& path) {
    try {
      OutputFile file(path, "--record", "the recording");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal(dir.path().string()),
            "--record '" + dir.path().string() +
                "' is a directory; name a regular file to write the recording to");
  EXPECT_NE(refusal("/dev/null").find("is a character device"), std::string::npos);
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refusal(fifo.string()).find("is a FIFO"), std::string::npos);
  EXPECT_NE(refusal((dir.path() / "no" / "such.cast").string()).find("No such file"),
            std::string::npos);
  // A regular file is emptied.
  const fs::path old = dir.write("old.cast", "old content");
  OutputFile emptied(old.string(), "--record", "the recording");
  EXPECT_EQ(fs::file_size(old), 0U);
}

// Flushes 50 bytes, then 100 more that a file size limit of 100 bytes stops half-way: the
// second flush fails with EFBIG. The limit is lifted again.
void fail_the_second_flush(OutputFile& file) {
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = before;
  small.rlim_cur = 100;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  file.write(std::string(50, 'a'));
  file.flush();
  file.write(std::string(100, 'b'));
  file.flush();
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, previous);
}

// The first error is kept and reported at the end; the run goes on meanwhile.
TEST(OutputFile, AWriteThatFailsIsReportedWhenItCloses) {
  const TempDir dir;
  OutputFile file((dir.path() / "big.cast").string(), "--record", "the recording");
  fail_the_second_flush(file);
  file.write("more");
  const std::string problem = file.close("the recording was not all written");
  EXPECT_EQ(problem, "--record '" + (dir.path() / "big.cast").string() +
                         "': the recording was not all written: File too large");
  EXPECT_EQ(fs::file_size(dir.path() / "big.cast"), 50U)
      << "cut back to the last whole flush, not left with half of the second";
}

// After a flush that failed, the file is cut back to the last whole one and what is written on
// its descriptor next (the crash handler's line) follows straight on, with no hole of NULs.
TEST(OutputFile, AfterAFailedFlushTheDescriptorWritesAtTheEndOfTheLastWholeOne) {
  const TempDir dir;
  const fs::path path = dir.path() / "big.cast";
  OutputFile file(path.string(), "--record", "the recording");
  fail_the_second_flush(file);
  ASSERT_EQ(::write(file.fd(), "c\n", 2), 2);
  EXPECT_EQ(file.close("lost"), "--record '" + path.string() + "': lost: File too large");
  EXPECT_EQ(contents_of(path), std::string(50, 'a') + "c\n");
}

TEST(Asciicast, InputModeSwitchesAreLeftOutOthersKept) {
  std::string carried;
  EXPECT_EQ(without_input_modes("a\033[?1002h\033[?1006hb\033[?2004lc", carried), "abc");
  EXPECT_EQ(without_input_modes("\033[?1049;1000;25h", carried), "\033[?1049;25h")
      << "the other modes of one sequence kept";
  EXPECT_EQ(without_input_modes("\033[?1049h\033[?25l\033[2J\033[?1004l\033", carried),
            "\033[?1049h\033[?25l\033[2J");
  EXPECT_EQ(carried, "\033") << "perhaps a switch's start";
  EXPECT_EQ(without_input_modes("[?10", carried), "");
  EXPECT_EQ(without_input_modes("03h\033[?1h\033[?12$p", carried), "\033[?1h\033[?12$p")
      << "a switch cut across outputs still left out; a request for a mode kept";
  EXPECT_EQ(carried, "");
  EXPECT_EQ(without_input_modes("\033[?h", carried), "\033[?h");
}

TEST(Asciicast, TheRecordingCarriesNoInputModes) {
  Recording recording;
  recording.writer.output(recording.start, "\033[?1049h\033[?100");
  recording.writer.output(recording.start, "2h\033[?1006hpicture\033[?2004h");
  const std::vector<std::string> lines = recording.lines();
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_EQ(Json::parse(lines[1])[2], "\033[?1049h");
  EXPECT_EQ(Json::parse(lines[2])[2], "picture");
}

TEST(Asciicast, EventTimesToTheMicrosecond) {
  std::array<char, kEventTimeSize> out{};
  const auto formatted = [&](std::int64_t nanoseconds) {
    return std::string(out.data(), format_event_time(nanoseconds, out));
  };
  EXPECT_EQ(formatted(0), "0.000000");
  EXPECT_EQ(formatted(1'499), "0.000001");
  EXPECT_EQ(formatted(12'345'678'900), "12.345679");
  EXPECT_EQ(formatted(-5), "0.000000");
  EXPECT_EQ(formatted(86'400'000'000'000), "86400.000000");
  // With the tail, a whole event, as the crash handler writes it.
  std::string line = "[";
  line += formatted(2'500'000);
  line += AsciicastWriter::output_event_tail("\033[?1049l\033[?1006l");
  const Json event = Json::parse(line);
  EXPECT_EQ(event[0], 0.0025);
  EXPECT_EQ(event[1], "o");
  EXPECT_EQ(event[2], "\033[?1049l\033[?1006l");
  EXPECT_TRUE(line.ends_with("]\n"));
}

TEST(OutputFile, AnExistingFileIsReplacedOnlyAtTheCommit) {
  const TempDir dir;
  const fs::path path = dir.write("old.cast", "earlier\n");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  {
    OutputFile file(path.string(), "--record", "the recording",
                    OutputFile::Existing::ReplacedAtCommit);
    file.write("new\n");
    file.flush();
    EXPECT_EQ(contents_of(path), "earlier\n") << "untouched before the commit";
  }
  EXPECT_EQ(contents_of(path), "earlier\n") << "never committed: left as it was";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "and nothing left beside it";
  {
    OutputFile file(path.string(), "--record", "the recording",
                    OutputFile::Existing::ReplacedAtCommit);
    file.write("new\n");
    file.commit();
    file.write("more\n");
    EXPECT_EQ(file.close("lost"), "");
  }
  EXPECT_EQ(contents_of(path), "new\nmore\n");
  EXPECT_EQ(fs::status(path).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

// A file the user may not write is refused, as the plain open refuses it, not replaced by a new
// one beside it. Root writes any file, so as root the check runs in a child that is user nobody.
TEST(OutputFile, AnExistingFileTheUserMayNotWriteIsRefusedNotReplaced) {
  const TempDir dir;
  const fs::path path = dir.write("old.cast", "earlier\n");
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(dir.path(), fs::perms::all);  // a new file could be made beside it
  std::string said;
  try {
    said = testing::said_as_nobody([&] {
      try {
        OutputFile file(path.string(), "--record", "the recording",
                        OutputFile::Existing::ReplacedAtCommit);
        file.write("new\n");
        file.commit();
        return "accepted: " + file.close("lost");
      } catch (const InputError& error) {
        return std::string(error.what());
      }
    });
  } catch (const std::runtime_error& failed) {
    said = failed.what();
  }
  fs::permissions(dir.path(), fs::perms::owner_all);
  EXPECT_EQ(said, "--record '" + path.string() + "': Permission denied");
  EXPECT_EQ(contents_of(path), "earlier\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "nothing left beside it";
}

TEST(OutputFile, AReplacementGoesThroughASymbolicLinkToItsFile) {
  const TempDir dir;
  const fs::path target = dir.write("target.cast", "earlier\n");
  const fs::path link = dir.path() / "link.cast";
  fs::create_symlink(target, link);
  OutputFile file(link.string(), "--record", "the recording",
                  OutputFile::Existing::ReplacedAtCommit);
  file.write("new\n");
  file.commit();
  EXPECT_EQ(file.close("lost"), "");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(contents_of(target), "new\n");
}

TEST(OutputFile, WhereNoNewFileCanBeMadeTheFileItselfIsEmptiedAtTheCommit) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "root writes into any directory";
  }
  const TempDir dir;
  const fs::path path = dir.write("old.cast", "earlier\n");
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  {
    OutputFile file(path.string(), "--record", "the recording",
                    OutputFile::Existing::ReplacedAtCommit);
    file.write("new\n");
    file.flush();
    EXPECT_EQ(contents_of(path), "earlier\n");
    file.commit();
    EXPECT_EQ(file.close("lost"), "");
  }
  EXPECT_EQ(contents_of(path), "new\n");
  fs::permissions(dir.path(), fs::perms::owner_all);
}

}  // namespace
}  // namespace donut
