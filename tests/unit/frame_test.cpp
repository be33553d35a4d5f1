// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <csignal>

#include <algorithm>
#include <clocale>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "donut/app/headless.hpp"
#include "donut/colour/palette.hpp"
#include "donut/colour/tone.hpp"
#include "donut/frame/ansi_frame.hpp"
#include "donut/frame/composers.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/text/input_error.hpp"
#include "donut/ui/status_line.hpp"

namespace donut {
namespace {

const LuminanceRamp kClassic("classic",
                             {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"}, "test");

Options dump_options(int width, int height) {
  Options options;
  options.run = kRunDump;
  options.width = width;
  options.height = height;
  return options;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

TEST(TextFrame, OneGlyphPerCoveredPixelAndBlankElsewhere) {
  Raster raster({3, 2, 2.0});
  raster.plot(raster.index(0, 0), 1.0F, 1.0F);
  raster.plot(raster.index(2, 1), 1.0F, -0.5F);
  CellFrame frame;
  compose_text(raster, {&kClassic}, frame);
  EXPECT_EQ(frame.to_text(), "@  \n  .\n");
  raster.clear();
  compose_text(raster, {&kClassic}, frame);
  EXPECT_EQ(frame.to_text(), "   \n   \n");
}

TEST(TextFrame, ShadesFollowTheIlluminationAndBlankCellsHaveNone) {
  Raster raster({4, 1, 2.0});
  raster.plot(raster.index(0, 0), 1.0F, 1.0F);
  raster.plot(raster.index(1, 0), 1.0F, 0.5F);
  raster.plot(raster.index(2, 0), 1.0F, std::numeric_limits<float>::quiet_NaN());
  CellFrame frame;
  compose_text(raster, {&kClassic}, frame);
  ASSERT_EQ(frame.width(), 4);
  EXPECT_EQ(frame.at(0, 0).foreground, perceived_shade(1.0F));  // its perceived lightness
  EXPECT_EQ(frame.at(1, 0).foreground, perceived_shade(0.5F));
  EXPECT_EQ(frame.at(2, 0).foreground, 0) << "not a number is the dimmest, as for the glyph";
  EXPECT_EQ(frame.at(3, 0), Cell{}) << "blank";
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(frame.at(x, 0).background, kNoShade) << "text mode has no background";
  }
  raster.clear();
  raster.plot(raster.index(3, 0), 1.0F, std::numeric_limits<float>::infinity());
  compose_text(raster, {&kClassic}, frame);
  EXPECT_EQ(frame.at(0, 0), Cell{}) << "a cleared cell loses its shade";
  EXPECT_EQ(frame.at(3, 0).foreground, 255);
}

TEST(Dump, PrintsExactlyHeightLinesOfWidthCharacters) {
  const RampLibrary ramps({kClassic});
  for (auto [width, height] :
       {std::pair{80, 24}, std::pair{1, 1}, std::pair{200, 60}, std::pair{13, 7}}) {
    std::ostringstream out;
    run_dump(dump_options(width, height), ramps, out);
    const std::string text = out.str();
    const auto lines = lines_of(text);
    ASSERT_EQ(static_cast<int>(lines.size()), height);
    for (const std::string& line : lines) {
      EXPECT_EQ(static_cast<int>(line.size()), width);
      EXPECT_EQ(line.find('\x1b'), std::string::npos);
    }
    EXPECT_EQ(text.back(), '\n');
  }
}

TEST(Dump, AMultibyteRampStillGivesWidthCellsALine) {
  // Shading blocks: three bytes each in UTF-8, one cell each on a terminal.
  const RampLibrary ramps({parse_ramp("glyphs = \xe2\x96\x91\xe2\x96\x92\xe2\x96\x93\xe2\x96\x88\n",
                                      "blocks", "test")});
  std::ostringstream out;
  const std::string previous = std::setlocale(LC_CTYPE, nullptr);
  if (std::setlocale(LC_CTYPE, "C.UTF-8") == nullptr) {  // as a terminal that shows them has it
    GTEST_SKIP() << "no C.UTF-8 locale here";
  }
  run_dump(dump_options(60, 20), ramps, out);
  std::setlocale(LC_CTYPE, "C");
  std::ostringstream refused;
  EXPECT_THROW(run_dump(dump_options(60, 20), ramps, refused), InputError) << "not in C";
  std::setlocale(LC_CTYPE, previous.c_str());
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 20U);
  bool multibyte = false;
  for (const std::string& line : lines) {
    const auto code_points = std::count_if(line.begin(), line.end(), [](char byte) {
      return (static_cast<unsigned char>(byte) & 0xC0U) != 0x80U;
    });
    EXPECT_EQ(code_points, 60) << line;
    multibyte = multibyte || line.size() > 60;
  }
  EXPECT_TRUE(multibyte) << "the picture should use the ramp";
}

TEST(Dump, FrameKIsAtStartPlusKOverFpsSeconds) {
  const RampLibrary ramps({kClassic});
  Options options = dump_options(80, 24);
  options.frames = 31;
  options.fps = 30;
  std::ostringstream dumped;
  run_dump(options, ramps, dumped);

  Options direct = dump_options(80, 24);
  direct.start.angles = advanced(options.start.angles, options.start.rates, 30.0 / 30.0);
  std::ostringstream expected;
  run_dump(direct, ramps, expected);
  EXPECT_EQ(dumped.str(), expected.str());

  std::ostringstream first;
  run_dump(dump_options(80, 24), ramps, first);
  EXPECT_NE(first.str(), dumped.str());

  // --paused is where the interactive program starts; a dump's frames are times all the same.
  options.start.paused = true;
  std::ostringstream paused;
  run_dump(options, ramps, paused);
  EXPECT_EQ(paused.str(), dumped.str());
}

Options benchmark_options(int frames) {
  Options options = dump_options(80, 24);
  options.run = kRunBenchmark;
  options.benchmark_frames = frames;
  return options;
}

TEST(Benchmark, PrintsOneLineWithTheFigures) {
  const RampLibrary ramps({kClassic});
  const Options options = benchmark_options(20);
  std::ostringstream out;
  run_benchmark(options, ramps, out);
  const std::string line = out.str();
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  for (const char* part : {"80x24", "20 frames", "fps", "median", "p99"}) {
    EXPECT_NE(line.find(part), std::string::npos) << line;
  }
}

// Progress shown on `shown` from the first frame on, every frame: as a run of hours does after
// its first seconds.
BenchmarkProgress every_frame_to(std::ostream& shown) {
  BenchmarkProgress progress;
  progress.out = &shown;
  progress.quiet_for = {};
  progress.every = {};
  return progress;
}

TEST(Benchmark, ALongRunShowsProgressInOneLineThatIsWipedBeforeTheFigures) {
  const RampLibrary ramps({kClassic});
  const Options options = benchmark_options(20);
  std::ostringstream out;
  std::ostringstream shown;
  run_benchmark(options, ramps, out, every_frame_to(shown));
  const std::string progress = shown.str();
  EXPECT_NE(progress.find("\rdonut-tui benchmark: frame 1 of 20 (5%), about "), std::string::npos)
      << progress;
  EXPECT_NE(progress.find("\rdonut-tui benchmark: frame 20 of 20 (100%), about 0 s left"),
            std::string::npos)
      << progress;
  EXPECT_EQ(progress.find('\n'), std::string::npos) << "one line, rewritten in place";
  // Wiped: back to the start of the line, blanks as wide as the longest report, back again.
  const std::size_t longest =
      std::string("donut-tui benchmark: frame 20 of 20 (100%), about 0 s left").size();
  const std::string wipe = "\r" + std::string(longest, ' ') + "\r";
  ASSERT_GE(progress.size(), wipe.size());
  EXPECT_EQ(progress.substr(progress.size() - wipe.size()), wipe);
  // The figures go to their own stream, as without progress.
  EXPECT_EQ(out.str().rfind("donut-tui benchmark: 80x24, ", 0), 0U) << out.str();
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
  // A short run says nothing: the default waits two seconds.
  std::ostringstream quiet;
  BenchmarkProgress short_run;
  short_run.out = &quiet;
  run_benchmark(options, ramps, out, short_run);
  EXPECT_EQ(quiet.str(), "");
}

TEST(Benchmark, AProgressLineIsCutToTheTerminalsWidth) {
  // Wider than the terminal, it would wrap, and each rewrite would leave a line behind.
  const RampLibrary ramps({kClassic});
  std::ostringstream out;
  std::ostringstream shown;
  BenchmarkProgress narrow = every_frame_to(shown);
  narrow.columns = [] { return 30; };
  run_benchmark(benchmark_options(5), ramps, out, narrow);
  const std::string progress = shown.str();
  ASSERT_NE(progress.find("\rdonut-tui benchmark: frame 1 "), std::string::npos) << progress;
  std::size_t from = 0;
  while ((from = progress.find('\r', from)) != std::string::npos) {
    const std::size_t next = progress.find('\r', from + 1);
    const std::size_t length = (next == std::string::npos ? progress.size() : next) - from - 1;
    EXPECT_LT(length, 30U) << progress;
    from = from + 1;
  }
}

// A signal that arrives during the last frame (here: while its progress is shown) stops the
// figures too, and the line is wiped; the caller then ends the program by that signal.
TEST(Benchmark, ASignalDuringTheLastFrameStopsTheFigures) {
  const RampLibrary ramps({kClassic});
  std::ostringstream out;
  std::ostringstream shown;
  static volatile std::sig_atomic_t arrived = 0;
  arrived = 0;
  BenchmarkProgress progress = every_frame_to(shown);
  progress.interrupted_by = &arrived;
  progress.columns = [] {
    arrived = SIGINT;
    return 80;
  };
  run_benchmark(benchmark_options(1), ramps, out, progress);
  EXPECT_EQ(out.str(), "");
  const std::string line = shown.str();
  ASSERT_NE(line.find("frame 1 of 1"), std::string::npos) << line;
  EXPECT_EQ(line.substr(line.rfind('\r', line.size() - 2)), "\r" + std::string(79, ' ') + "\r");
}

TEST(FrameTimes, MedianAndTailAtEverySpeed) {
  using std::chrono::microseconds;
  FrameTimes fast;
  EXPECT_EQ(fast.quantile_ms(0.5), 0.0);
  for (int frame = 0; frame < 99; ++frame) {
    fast.add(microseconds(40));
  }
  fast.add(microseconds(900));
  EXPECT_DOUBLE_EQ(fast.quantile_ms(0.5), 0.0405);
  EXPECT_DOUBLE_EQ(fast.quantile_ms(0.99), 0.0405);
  EXPECT_DOUBLE_EQ(fast.quantile_ms(1.0), 0.9005);
  // Frames slower than 100 ms count by the millisecond: a 5 fps run's median is 200 ms, not
  // the last microsecond bucket's 99.999 ms.
  FrameTimes slow;
  slow.add(microseconds(199'700));
  slow.add(microseconds(200'100));
  slow.add(microseconds(1'600'000));
  EXPECT_DOUBLE_EQ(slow.quantile_ms(0.5), 200.5);
  EXPECT_DOUBLE_EQ(slow.quantile_ms(0.99), 1600.5);
  // Beyond 1000 s, the last bucket.
  slow.add(microseconds(5'000'000'000LL));
  EXPECT_DOUBLE_EQ(slow.quantile_ms(1.0), 999'999.5);
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// Sets LC_CTYPE for one test and puts it back.
class CtypeLocale {
 public:
  explicit CtypeLocale(const char* name) : previous_(std::setlocale(LC_CTYPE, nullptr)) {
    std::setlocale(LC_CTYPE, name);
  }
  CtypeLocale(const CtypeLocale&) = delete;
  CtypeLocale& operator=(const CtypeLocale&) = delete;
  ~CtypeLocale() { std::setlocale(LC_CTYPE, previous_.c_str()); }

 private:
  std::string previous_;
};

// `line` without its SGR sequences (ESC [ ... m), as code points.
std::u32string visible_code_points(const std::string& line, int* sequences) {
  std::u32string cells;
  for (std::size_t i = 0; i < line.size();) {
    if (line[i] == '\x1b') {
      const auto end = line.find('m', i);
      EXPECT_NE(end, std::string::npos) << line;
      EXPECT_EQ(line[i + 1], '[');
      ++*sequences;
      i = end + 1;
      continue;
    }
    const auto lead = static_cast<unsigned char>(line[i]);
    const std::size_t length = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    char32_t code = length == 1 ? lead : lead & (0x7FU >> length);
    for (std::size_t k = 1; k < length; ++k) {
      code = code << 6U | (static_cast<unsigned char>(line[i + k]) & 0x3FU);
    }
    cells += code;
    i += length;
  }
  return cells;
}

TEST(Dump, EveryModeGivesHeightLinesOfWidthCellsAndColourOnlyWhenAsked) {
  const CtypeLocale utf8("C.UTF-8");
  const RampLibrary ramps({kClassic});
  for (const ModeSpec& mode : render_modes()) {
    for (const char* palette : {"off", "ice"}) {
      Options options = dump_options(61, 19);
      options.start.mode = mode.mode;
      options.start.palette = find_palette(palette);
      std::ostringstream out;
      run_dump(options, ramps, out);
      const auto lines = lines_of(out.str());
      ASSERT_EQ(lines.size(), 19U) << mode.name << " " << palette;
      int sequences = 0;
      int drawn = 0;
      for (const std::string& line : lines) {
        const std::u32string cells = visible_code_points(line, &sequences);
        EXPECT_EQ(cells.size(), 61U) << mode.name << " " << palette << ": " << line;
        drawn += static_cast<int>(
            std::count_if(cells.begin(), cells.end(), [](char32_t c) { return c != U' '; }));
      }
      EXPECT_GT(drawn, 61 * 19 / 5) << mode.name;
      EXPECT_EQ(sequences > 0, std::string(palette) != "off") << mode.name << " " << palette;
    }
  }
}

TEST(Dump, ColourIsTheFramesShadesThroughThePalette) {
  // A text frame's cells in ice at 256 colours: each glyph is preceded by the SGR of its shade's
  // level, and every line that set a colour ends with a reset.
  const CtypeLocale utf8("C.UTF-8");
  Raster raster({3, 1, 2.0});
  raster.plot(raster.index(0, 0), 1.0F, kBrightest);  // the palette's top is a highlight's
  raster.plot(raster.index(1, 0), 1.0F, 0.0F);
  CellFrame frame;
  compose_text(raster, {&kClassic}, frame);
  const ColourPalette& ice = colour_palettes()[find_palette("ice")];
  const auto colours = palette_colours(ice, ColourDepth::Indexed);
  const std::string text = to_ansi(frame, colours, ColourDepth::Indexed);
  EXPECT_EQ(text, "\x1b[0;38;5;" + std::to_string(colours.back().value) + "m@\x1b[0;38;5;" +
                      std::to_string(colours.front().value) + "m.\x1b[0m \n");
  const auto direct = palette_colours(ice, ColourDepth::Direct);
  ASSERT_EQ(direct.size(), kDirectLevels);
  EXPECT_NE(to_ansi(frame, direct, ColourDepth::Direct).find("\x1b[0;38;2;"), std::string::npos);
}

// --dump and snapshots at 256 colours dither between the two nearest levels as the view does: a
// flat shade's cells average to its 24-bit colour's luminance.
TEST(Dump, TwoHundredFiftySixColoursAreDitheredToTheTwentyFourBitColour) {
  const std::size_t ice = find_palette("ice");
  const ColourPalette& palette = colour_palettes()[ice];
  CellFrame frame;
  frame.resize(64, 64);
  const std::int16_t shade = 140;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      frame.at(x, y) = {U'@', shade, kNoShade};
    }
  }
  const std::string text = to_ansi(frame, ice, ColourDepth::Indexed);
  double total = 0.0;
  int cells = 0;
  std::set<int> numbers;
  for (std::size_t at = text.find("38;5;"); at != std::string::npos;
       at = text.find("38;5;", at + 1)) {
    const int number = std::stoi(text.substr(at + 5));
    numbers.insert(number);
    const std::size_t end = text.find('m', at);
    std::size_t next = text.find("\x1b[", end);
    const std::size_t stop = next == std::string::npos ? text.size() : next;
    const auto run = static_cast<int>(std::count(text.begin() + static_cast<long>(end),
                                                 text.begin() + static_cast<long>(stop), '@'));
    total += run * luminance_of(xterm_rgb(static_cast<short>(number)));
    cells += run;
  }
  ASSERT_EQ(cells, 64 * 64);
  EXPECT_EQ(numbers.size(), 2U);
  const double wanted = luminance_of(
      palette.colours24[palette_level(static_cast<std::uint8_t>(shade), kDirectLevels)]);
  EXPECT_NEAR(total / cells, wanted, 0.002);
}

// The terminal's own colours: in every mode, and in place of 24-bit ones too, --dump sends colour
// numbers 0-15 alone (38;5;N and 48;5;N), so that the picture takes the terminal's scheme.
TEST(Dump, TheTerminalsOwnColoursAreNumbersBelowSixteen) {
  const CtypeLocale utf8("C.UTF-8");
  const RampLibrary ramps({kClassic});
  for (const ModeSpec& mode : render_modes()) {
    for (ColourDepth depth : {ColourDepth::Indexed, ColourDepth::Direct}) {
      Options options = dump_options(61, 19);
      options.start.mode = mode.mode;
      options.start.palette = find_palette("ansi");
      options.dump_depth = depth;
      std::ostringstream out;
      run_dump(options, ramps, out);
      const std::string text = out.str();
      std::set<int> numbers;
      for (std::size_t at = text.find("\x1b["); at != std::string::npos;
           at = text.find("\x1b[", at + 1)) {
        const std::string sgr = text.substr(at + 2, text.find('m', at) - at - 2);
        std::vector<int> parameters;
        std::istringstream items(sgr);
        for (std::string item; std::getline(items, item, ';');) {
          parameters.push_back(std::stoi(item));
        }
        for (std::size_t k = 0; k < parameters.size(); ++k) {
          if (parameters[k] == 38 || parameters[k] == 48) {
            ASSERT_LT(k + 2, parameters.size()) << sgr;
            EXPECT_EQ(parameters[k + 1], 5) << mode.name << ": " << sgr;
            EXPECT_LT(parameters[k + 2], 16) << mode.name << ": " << sgr;
            numbers.insert(parameters[k + 2]);
            k += 2;
          } else {
            EXPECT_TRUE(parameters[k] == 0 || parameters[k] == 7) << mode.name << ": " << sgr;
          }
        }
      }
      EXPECT_GE(numbers.size(), 5U) << mode.name << ": the picture takes many of them";
    }
  }
}

TEST(Dump, ASubCellModeNeedsAUtf8Locale) {
  const CtypeLocale plain("C");
  const RampLibrary ramps({kClassic});
  Options options = dump_options(40, 12);
  options.start.mode = RenderMode::Braille;
  std::ostringstream out;
  try {
    run_dump(options, ramps, out);
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("--mode braille"), std::string::npos) << message;
    EXPECT_NE(message.find("locale (C uses"), std::string::npos) << message;
    EXPECT_NE(message.find("UTF-8"), std::string::npos) << message;
  }
  EXPECT_TRUE(out.str().empty());
  options.start.mode = RenderMode::Text;
  run_dump(options, ramps, out);
  EXPECT_EQ(lines_of(out.str()).size(), 12U);
}

}  // namespace
}  // namespace donut
