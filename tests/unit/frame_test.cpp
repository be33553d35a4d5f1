#include <gtest/gtest.h>

#include <sstream>

#include "donut/frame_renderer.hpp"
#include "donut/headless.hpp"
#include "donut/status_line.hpp"
#include "donut/text_frame.hpp"

namespace donut {
namespace {

const LuminanceRamp kClassic("classic",
                             {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"}, "test");

Options dump_options(int width, int height) {
  Options options;
  options.dump = true;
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
  TextFrame frame;
  compose_text(raster, kClassic, frame);
  EXPECT_EQ(frame.to_string(), "@  \n  .\n");
  raster.clear();
  compose_text(raster, kClassic, frame);
  EXPECT_EQ(frame.to_string(), "   \n   \n");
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
}

TEST(Benchmark, PrintsOneLineWithTheFigures) {
  const RampLibrary ramps({kClassic});
  Options options = dump_options(80, 24);
  options.dump = false;
  options.benchmark_frames = 20;
  std::ostringstream out;
  run_benchmark(options, ramps, out);
  const std::string line = out.str();
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  for (const char* part : {"80x24", "20 frames", "fps", "median", "p99"}) {
    EXPECT_NE(line.find(part), std::string::npos) << line;
  }
}

TEST(StatusLine, ShowsTheStateAndFitsTheWidth) {
  DonutState state;
  state.paused = true;
  Model model(state, {120, 30, 2.0});
  const std::string wide = status_line(model, "classic", 200);
  const std::string counts = "samples " + std::to_string(model.cloud().counts().theta) + "x" +
                             std::to_string(model.cloud().counts().phi);
  for (const std::string& part :
       {std::string("PAUSED  x 1.20 y 0.35 z 0.60  R 2.00  "), counts, std::string("persp"),
        std::string("light front"), std::string("ramp classic"), std::string("? help")}) {
    EXPECT_NE(wide.find(part), std::string::npos) << wide;
  }
  EXPECT_EQ(wide.find("fps"), std::string::npos) << "paused: no frame rate";
  model.toggle_pause();
  EXPECT_NE(status_line(model, "classic", 200).find("  30 fps  "), std::string::npos);
  // At 80 columns (79 usable) the frame rate and the sample counts give way first.
  for (bool paused : {false, true}) {
    if (model.paused() != paused) {
      model.toggle_pause();
    }
    const std::string line = status_line(model, "letters", 79);
    for (const char* part : {"x 1.20", "R 2.00", "persp", "light front", "ramp letters", "? help"}) {
      EXPECT_NE(line.find(part), std::string::npos) << line;
    }
  }
  for (int width : {0, 5, 20, 40, 60, 80}) {
    EXPECT_LE(static_cast<int>(status_line(model, "classic", width).size()), width);
  }
  EXPECT_NE(status_line(model, "classic", 50).find("? help"), std::string::npos);
  model.scale_density(1.25);
  EXPECT_NE(status_line(model, "classic", 200).find(" (density 1.25)"), std::string::npos);
}

TEST(StatusLine, ShowsTheMeasuredRateOnlyWhenItLags) {
  Model model(DonutState{}, {200, 50, 2.0}, 30);
  EXPECT_NE(status_line(model, "classic", 200, 29.5).find("  30 fps"), std::string::npos);
  EXPECT_NE(status_line(model, "classic", 200, 12.2).find("12/30 fps"), std::string::npos);
  EXPECT_NE(status_line(model, "classic", 60, 12.2).find("12/30 fps"), std::string::npos);
}

}  // namespace
}  // namespace donut
