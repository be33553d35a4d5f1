// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "as_nobody.hpp"
#include "donut/app/headless.hpp"
#include "donut/colour/palette.hpp"
#include "donut/options/config_file.hpp"
#include "donut/options/option_table.hpp"
#include "donut/options/options.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/sampling.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/text/utf8.hpp"
#include "donut/ui/looks.hpp"
#include "error_of.hpp"
#include "temp_dir.hpp"

namespace donut {
namespace {

std::variant<Options, EarlyExit> parse(std::vector<std::string> args) {
  args.insert(args.begin(), "donut-tui");
  return parse_command_line(args);
}

Options parse_ok(const std::vector<std::string>& args) {
  auto result = parse(args);
  if (const auto* early = std::get_if<EarlyExit>(&result)) {
    ADD_FAILURE() << "refused: " << early->err;
    return {};
  }
  return std::get<Options>(result);
}

TEST(Options, ALookSetsItsFieldsAndTheOptionsAfterItOverride) {
  const Options glacier = parse_ok({"--look", "glacier"});
  ASSERT_TRUE(glacier.look.has_value());
  EXPECT_EQ(looks()[*glacier.look].name, "glacier");
  EXPECT_EQ(glacier.start.mode, RenderMode::Quadrant);
  EXPECT_EQ(glacier.start.palette, find_palette("ice"));
  EXPECT_EQ(glacier.start.light, 1);  // above
  EXPECT_EQ(glacier.start.ambient, 0.15);
  EXPECT_EQ(glacier.start.specular, 0.6);
  EXPECT_EQ(glacier.ramp, "classic");
  EXPECT_EQ(parse_ok({"--look", "phosphor"}).ramp, "fine");
  // Wherever --mode comes on the line, it overrides the look's mode; the rest stays the look's.
  const Options half = parse_ok({"--mode", "half", "--look", "glacier"});
  EXPECT_EQ(half.start.mode, RenderMode::Half);
  EXPECT_EQ(half.start.palette, find_palette("ice"));
  EXPECT_FALSE(parse_ok({}).look.has_value());
}

TEST(Options, AnUnknownLookIsOneLineNamingTheLooks) {
  const auto result = parse({"--look", "bad"});
  const auto* early = std::get_if<EarlyExit>(&result);
  ASSERT_NE(early, nullptr);
  EXPECT_EQ(early->code, 2);
  EXPECT_NE(early->err.find("--look 'bad' is unknown; use one of " + look_names()),
            std::string::npos)
      << early->err;
  EXPECT_EQ(std::count(early->err.begin(), early->err.end(), '\n'), 1) << early->err;
}

TEST(Options, Defaults) {
  const Options options = parse_ok({});
  EXPECT_EQ(options.start.rates, kDefaultRates);
  EXPECT_EQ(options.start.angles, EulerAngles{});
  EXPECT_EQ(options.start.major_radius, 2.0);
  EXPECT_EQ(options.start.density, 1.0);
  EXPECT_FALSE(options.start.samples);
  EXPECT_EQ(options.start.projection, Projection::Perspective);
  EXPECT_FALSE(options.start.paused);
  EXPECT_EQ(options.ramp, "classic");
  EXPECT_EQ(options.fps, 30);
  EXPECT_EQ(options.cell_aspect, 2.0);
  EXPECT_EQ(options.start.toward_light, kLightFromViewer);
  EXPECT_EQ(options.start.light, 0);
  EXPECT_TRUE(options.status_line);
  EXPECT_EQ(options.run, kRunInteractive);
  EXPECT_EQ(options.frames, 1);
  EXPECT_EQ(options.width, 80);
  EXPECT_EQ(options.height, 24);
  EXPECT_FALSE(options.benchmark_frames);
  EXPECT_TRUE(options.mouse);
  EXPECT_FALSE(options.screensaver);
  EXPECT_EQ(options.start.speed, 5);
  EXPECT_FALSE(options.tour);
  EXPECT_TRUE(options.record.empty());
  EXPECT_FALSE(options.printed_config);
}

// The range text is the row's bounds and choices, never restated: each bound refuses the value
// just past it, and --help shows the text.
TEST(Options, TheRangeTextIsTheBounds) {
  for (const OptionRow& row : option_table()) {
    const std::string range = row.range();
    if (row.bounds && row.kind == ValueKind::Number) {
      EXPECT_EQ(range, number_text(row.bounds->low) + " to " + number_text(row.bounds->high))
          << row.names;
      EXPECT_THROW(row.number(number_text(row.bounds->high + 1), "x"), InputError) << row.names;
      EXPECT_THROW(row.number(number_text(row.bounds->low - 1), "x"), InputError) << row.names;
    }
    for (const std::string& choice : row.choices) {
      EXPECT_NE(range.find(choice), std::string::npos) << row.names << ": " << choice;
    }
    if (!range.empty()) {
      EXPECT_NE(row.help().find(range), std::string::npos) << row.names;
    }
  }
  EXPECT_EQ(find_option("--size")->range(), "12x5 to 1000x1000");
  EXPECT_EQ(find_option("--rates")->range().rfind("each ", 0), 0U);
  EXPECT_EQ(find_option("--projection")->range(), "perspective or orthographic");
  EXPECT_EQ(find_option("--projection")->default_value, "perspective");
  EXPECT_EQ(find_option("--radius")->default_value, number_text(Options{}.start.major_radius));
}

TEST(Options, EveryOptionIsRead) {
  const Options options = parse_ok({"--rates",
                                    "0.5,-1,2",
                                    "--angles=-1,7,0.25",
                                    "--radius",
                                    "3.5",
                                    "--ramp",
                                    "smooth",
                                    "--fps",
                                    "60",
                                    "--cell-aspect",
                                    "2.2",
                                    "--light",
                                    "0,3,-4",
                                    "--projection",
                                    "orthographic",
                                    "--no-hud",
                                    "--paused",
                                    "--dump",
                                    "--frames",
                                    "7",
                                    "--size",
                                    "100x40"});
  EXPECT_EQ(options.start.rates, (AngularRates{0.5, -1, 2}));
  EXPECT_NEAR(options.start.angles.alpha, kTwoPi - 1, 1e-12);
  EXPECT_NEAR(options.start.angles.beta, 7 - kTwoPi, 1e-12);
  EXPECT_EQ(options.start.major_radius, 3.5);
  EXPECT_EQ(options.ramp, "smooth");
  EXPECT_EQ(options.fps, 60);
  EXPECT_EQ(options.cell_aspect, 2.2);
  EXPECT_NEAR(options.start.toward_light.y, 0.6, 1e-15);
  EXPECT_NEAR(options.start.toward_light.z, -0.8, 1e-15);
  EXPECT_EQ(options.start.light, -1);
  // A preset's direction, however written, is that preset.
  EXPECT_EQ(parse_ok({"--light", "0,1,-1"}).start.light, 1) << "above, donut.c's";
  EXPECT_EQ(parse_ok({"--light", "0,0,-3"}).start.light, 0) << "front, the default";
  // Huge and tiny components are directions too.
  for (const char* light : {"0,1e308,1e308", "1e-310,0,0"}) {
    const Vec3d toward = parse_ok({"--light", light}).start.toward_light;
    EXPECT_NEAR(length(toward), 1.0, 1e-15) << light;
  }
  EXPECT_NEAR(parse_ok({"--light", "0,1e308,1e308"}).start.toward_light.y, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(options.start.projection, Projection::Orthographic);
  EXPECT_FALSE(options.status_line);
  EXPECT_TRUE(options.start.paused);
  EXPECT_EQ(options.run, kRunDump);
  EXPECT_EQ(options.frames, 7);
  EXPECT_EQ(options.width, 100);
  EXPECT_EQ(options.height, 40);
  // The interactive run's own.
  const Options interactive =
      parse_ok({"--no-mouse", "-s", "--record", "run.cast", "--frame-log", "frames.log"});
  EXPECT_FALSE(interactive.mouse);
  EXPECT_TRUE(interactive.screensaver);
  EXPECT_EQ(interactive.record, "run.cast");
  EXPECT_EQ(interactive.frame_log, "frames.log");
  EXPECT_TRUE(parse_ok({"--screensaver"}).screensaver);
  // A flag can be turned off again, as one set in the config file must be.
  EXPECT_FALSE(parse_ok({"--paused", "--paused=false"}).start.paused);
}

// The message a command line is refused with, or "" when it is not.
std::string refusal_of(const std::vector<std::string>& args) {
  const auto result = parse(args);
  const auto* early = std::get_if<EarlyExit>(&result);
  return early != nullptr && early->code == kExitUsage ? early->err : "";
}

TEST(Options, AFlagTakesTrueOrFalseAndAModeTurnedOffIsNoMode) {
  // As strictly as in the config file: not yes, on, 1, -1 or 10, which CLI11 would take.
  EXPECT_TRUE(parse_ok({"--paused=true"}).start.paused);
  for (const char* value : {"yes", "on", "1", "-1", "10", "TRUE", "maybe"}) {
    const std::string message = refusal_of({std::string("--paused=") + value});
    EXPECT_NE(message.find("--paused: expects true or false, got '" + std::string(value) + "'"),
              std::string::npos)
        << value << ": " << message;
  }
  // --dump=false asks for no dump: what follows is judged as without it.
  EXPECT_EQ(parse_ok({"--dump", "--dump=false"}).run, kRunInteractive);
  EXPECT_EQ(refusal_of({"--dump=false", "--size", "20x6"}), refusal_of({"--size", "20x6"}));
  EXPECT_NE(refusal_of({"--size", "20x6"}), "");
  EXPECT_TRUE(parse_ok({"--dump=false", "--benchmark", "5"}).benchmark_frames);
  EXPECT_EQ(parse_ok({"--help=false", "--version=false"}).fps, 30);  // the live run's options
  EXPECT_EQ(parse_ok({"--print-config=false", "--dump"}).run, kRunDump);
}

TEST(Options, ALightPresetByName) {
  for (std::size_t i = 0; i < light_presets().size(); ++i) {
    const LightPreset& preset = light_presets()[i];
    const Options options = parse_ok({"--light", std::string(preset.name)});
    EXPECT_EQ(options.start.light, static_cast<int>(i)) << preset.name;
    EXPECT_EQ(options.start.toward_light, preset.toward) << preset.name;
  }
  const auto early = std::get<EarlyExit>(parse({"--light", "sideways"}));
  EXPECT_NE(early.err.find("--light 'sideways' is unknown; use X,Y,Z or one of front, above"),
            std::string::npos)
      << early.err;
}

TEST(Options, SamplesDensityAndBenchmark) {
  EXPECT_EQ(parse_ok({"--samples", "90x315"}).start.samples, (SampleCounts{90, 315}));
  EXPECT_EQ(parse_ok({"--density", "0.5"}).start.density, 0.5);
  const Options bench = parse_ok({"--benchmark", "500", "--size", "200x60"});
  EXPECT_EQ(bench.benchmark_frames, 500);
  EXPECT_EQ(bench.width, 200);
  EXPECT_EQ(parse_ok({"--list-ramps"}).run, kRunListRamps);
  EXPECT_EQ(parse_ok({"--colour", "amber"}).start.palette, find_palette("amber"));
  EXPECT_EQ(parse_ok({"--color", "ice"}).start.palette, find_palette("ice"));
  EXPECT_EQ(parse_ok({}).start.palette, 0U);
}

TEST(Options, HelpAndVersion) {
  const auto help = std::get<EarlyExit>(parse({"--help"}));
  EXPECT_EQ(help.code, 0);
  for (const char* word :
       {"--rates",      "--angles",  "--radius",       "--density", "--samples",    "--ramp",
        "--list-ramps", "--fps",     "--cell-aspect",  "--light",   "--projection", "--no-hud",
        "--paused",     "--dump",    "--frames",       "--size",    "--benchmark",  "--frame-log",
        "--colour",     "--version", "pause or resume"}) {
    EXPECT_NE(help.out.find(word), std::string::npos) << word;
  }
  for (const ColourPalette& palette : colour_palettes()) {
    EXPECT_NE(help.out.find(std::string(palette.name)), std::string::npos) << palette.name;
  }
  const auto version_exit = std::get<EarlyExit>(parse({"--version"}));
  EXPECT_EQ(version_exit.code, 0);
  EXPECT_EQ(version_exit.out, "donut-tui " + std::string(version()) + "\n");
}

struct BadInput {
  std::vector<std::string> args;
  std::string expected;  // part of the message
};

void PrintTo(const BadInput& input, std::ostream* out) {
  for (const std::string& arg : input.args) {
    *out << "'" << arg << "' ";
  }
}

class BadOptions : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadOptions, AreRefusedWithOneClearLine) {
  const auto result = parse(GetParam().args);
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(result));
  const auto& early = std::get<EarlyExit>(result);
  EXPECT_EQ(early.code, kExitUsage);
  EXPECT_TRUE(early.out.empty());
  EXPECT_EQ(early.err.rfind("donut-tui: ", 0), 0U) << early.err;
  EXPECT_EQ(early.err.find('\n'), early.err.size() - 1) << "one line: " << early.err;
  EXPECT_NE(early.err.find(GetParam().expected), std::string::npos) << early.err;
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadOptions,
    ::testing::Values(
        BadInput{{"--rates", "nan,0,0"}, "finite"}, BadInput{{"--rates", "inf,0,0"}, "finite"},
        BadInput{{"--rates", "1,2"}, "3 comma-separated"},
        BadInput{{"--rates", "1,2,3,4"}, "3 comma-separated"},
        BadInput{{"--rates", "a,b,c"}, "expects a number"},
        BadInput{{"--rates", "11,0,0"}, "out of range"}, BadInput{{"--speed", "bad"}, "--speed"},
        BadInput{{"--speed", "0"}, "out of range"}, BadInput{{"--speed", "5.5"}, "whole"},
        BadInput{{"--tour", "1"}, "out of range"}, BadInput{{"--rates=-10.5,0,0"}, "out of range"},
        BadInput{{"--rates", "1,,0"}, "expects a number"},
        BadInput{{"--angles", "0,0,-inf"}, "finite"},
        BadInput{{"--angles", "1e999,0,0"}, "beyond what a double holds"},
        BadInput{{"--radius", "0"}, "out of range"}, BadInput{{"--radius", "-2"}, "out of range"},
        BadInput{{"--radius", "0.5"}, "out of range"}, BadInput{{"--radius", "11"}, "out of range"},
        BadInput{{"--radius", "nan"}, "finite"}, BadInput{{"--radius", "2x"}, "expects a number"},
        BadInput{{"--radius", ""}, "expects a number"},
        BadInput{{"--density", "0"}, "out of range"}, BadInput{{"--density", "-1"}, "out of range"},
        BadInput{{"--density", "1e9"}, "out of range"}, BadInput{{"--density", "inf"}, "finite"},
        BadInput{{"--samples", "90"}, "two whole numbers"},
        BadInput{{"--samples", "0x100"}, "out of range"},
        BadInput{{"--samples", "3x100"}, "out of range"},
        BadInput{{"--samples", "100000x100000"}, "use at most"},
        BadInput{{"--samples", "99999999999x5"}, "far too large"},
        BadInput{{"--samples", "1.5x20"}, "whole number"},
        BadInput{{"--samples", "90x315", "--density", "2"}, "leave out --density"},
        BadInput{{"--shape", "knot:p=1.5"}, "--shape p expects a whole number, got '1.5'"},
        BadInput{{"--shape", "knot:q=3,p=2.0001"}, "--shape p expects a whole number"},
        BadInput{{"--radius", "3", "--shape", "torus:r=0.5,R=4"},
                 "--radius and --shape R= both set the torus's major radius; give one of them"},
        BadInput{{"--fps", "0"}, "out of range"}, BadInput{{"--fps", "241"}, "out of range"},
        BadInput{{"--fps", "30.5"}, "whole number"}, BadInput{{"--fps", "-5"}, "out of range"},
        BadInput{{"--cell-aspect", "0"}, "out of range"},
        BadInput{{"--cell-aspect", "nan"}, "finite"},
        BadInput{{"--cell-aspect", "100"}, "out of range"},
        BadInput{{"--light", "0,0,0"}, "no direction"},
        BadInput{{"--light", "0,-0,0"}, "no direction"}, BadInput{{"--light", "0,nan,1"}, "finite"},
        BadInput{{"--light", "1,0"}, "3 comma-separated"},
        BadInput{{"--projection", "fisheye"}, "perspective or orthographic"},
        BadInput{{"--colour", "plaid"},
                 "--colour 'plaid' is unknown; use one of off, gray, amber, ice, fire, green"},
        BadInput{{"--color=ICE"}, "--color 'ICE' is unknown"},
        BadInput{{"--color"}, "--color: 1 required NAME missing"},
        BadInput{{"--light", "1e-400,0,0"}, "--light '1e-400' is too close to 0 for a double"},
        BadInput{{"--radius", "1e309"}, "--radius '1e309' is beyond what a double holds"},
        BadInput{{"--colour", "ice", "--color", ""}, "--color '' is unknown"},
        BadInput{{"--dump", "--size", "0x10"}, "out of range"},
        BadInput{{"--dump", "--size", "100000x100000"}, "out of range"},
        BadInput{{"--dump", "--size", "80-24"}, "two whole numbers"},
        BadInput{{"--dump", "--frames", "0"}, "out of range"},
        BadInput{{"--dump", "--frames", "-3"}, "out of range"},
        BadInput{{"--frames", "3"}, "only applies to --dump"},
        BadInput{{"--size", "80x24"}, "only applies to --dump"},
        BadInput{{"--benchmark", "0"}, "out of range"},
        BadInput{{"--benchmark", "10", "--dump"}, "choose one"},
        BadInput{{"--dump", "--frame-log", "f.txt"},
                 "--frame-log only applies to the interactive run, not to --dump"},
        BadInput{{"--list-ramps", "--dump"}, "--dump and --list-ramps are separate modes"},
        BadInput{{"--benchmark", "5", "--list-ramps"}, "are separate modes; choose one"},
        BadInput{{"--list-ramps", "--frame-log", "f.txt"}, "not to --list-ramps"},
        BadInput{{"--list-ramps", "--radius", "3"}, "--radius only applies to"},
        BadInput{{"--version", "extra"}, "unexpected argument 'extra'"},
        BadInput{{"--help", "extra"}, "unexpected argument 'extra'"},
        BadInput{{"--help", "--radius", "3"}, "--help takes no other options; leave out --radius"},
        BadInput{{"--color", "ice", "--version"}, "leave out --color"},
        BadInput{{"--version", "--help"}, "--help and --version are separate modes"},
        BadInput{{"--dump", "--size", "11x24"}, "use 12x5 to 1000x1000"},
        BadInput{{"--benchmark", "5", "--size", "80x4"}, "use 12x5 to 1000x1000"},
        BadInput{{"--frame-log", ""}, "--frame-log needs a file name"},
        BadInput{{"--no-such-option"}, "--no-such-option"}, BadInput{{"stray"}, "stray"},
        BadInput{{"--radius"}, "--radius"}));

// The README's rule: at most one mode; the donut's settings go with every mode that draws it
// (and --ramp with --list-ramps too), --frames with --dump, --size with --dump and --benchmark,
// --frame-log with the interactive run; --help and --version take nothing else.
TEST(Options, OneRuleForModesAndTheOptionsThatGoWithThem) {
  const std::map<std::string, std::vector<std::string>> modes = {
      {"interactive", {}},
      {"--dump", {"--dump"}},
      {"--benchmark", {"--benchmark", "3"}},
      {"--list-ramps", {"--list-ramps"}},
      {"--help", {"--help"}},
      {"--version", {"--version"}},
      {"--print-config", {"--print-config"}}};
  // The donut's settings also go with --print-config, as the config file's keys.
  const std::set<std::string> drawing = {"interactive", "--dump", "--benchmark", "--print-config"};
  std::set<std::string> drawing_and_list = drawing;
  drawing_and_list.insert("--list-ramps");
  const testing::TempDir directory;
  const std::string config = directory.write("config.toml", "").string();
  const std::vector<std::pair<std::vector<std::string>, std::set<std::string>>> options = {
      {{"--rates", "1,2,3"}, drawing},
      {{"--angles", "1,2,3"}, drawing},
      {{"--radius", "3"}, drawing},
      {{"--shape", "sphere"}, drawing},
      {{"--density", "2"}, drawing},
      {{"--samples", "90x90"}, drawing},
      {{"--ramp", "classic"}, drawing_and_list},
      {{"--fps", "60"}, drawing},
      {{"--cell-aspect", "2.5"}, drawing},
      {{"--light", "0,1,-1"}, drawing},
      {{"--projection", "orthographic"}, drawing},
      {{"--colour", "ice"}, drawing},
      {{"--palette", "#201000,#ffffe0"}, drawing},
      {{"--color", "ice"}, drawing},
      {{"--mode", "braille"}, drawing},
      {{"--ambient", "0.2"}, drawing},
      {{"--specular", "0.5"}, drawing},
      {{"--shadows", "off"}, drawing},
      {{"--look", "glacier"}, drawing},
      {{"--speed", "7"}, drawing},
      {{"--no-hud"}, drawing},
      {{"--paused"}, drawing},
      {{"--frames", "2"}, {"--dump"}},
      {{"--size", "40x12"}, {"--dump", "--benchmark"}},
      {{"--frame-log", "frames.log"}, {"interactive"}},
      {{"--record", "run.cast"}, {"interactive"}},
      {{"--model", std::string(DONUT_SOURCE_DIR) + "/assets/models/gem.obj"}, drawing},
      {{"--no-mouse"}, {"interactive", "--print-config"}},
      {{"--screensaver"}, {"interactive"}},
      {{"-s"}, {"interactive"}},
      {{"--tour", "30"}, {"interactive"}},
      {{"--config", config},
       {"interactive", "--dump", "--benchmark", "--list-ramps", "--print-config"}},
  };
  // Every option --help lists has a row here, or is a mode.
  const std::string help = std::get<EarlyExit>(parse({"--help"})).out;
  std::istringstream lines(help.substr(0, help.find("Keys while it runs")));
  int seen = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first.rfind("-", 0) != 0) {
      continue;
    }
    std::istringstream names(first);
    for (std::string name; std::getline(names, name, ',');) {
      const bool listed = modes.count(name) > 0 || name == "-h" ||
                          std::any_of(options.begin(), options.end(), [&name](const auto& option) {
                            return option.first.front() == name;
                          });
      EXPECT_TRUE(listed) << name << " from --help has no place in the rule";
      ++seen;
    }
  }
  EXPECT_GE(seen, 30) << help;  // the loop read the listing
  for (const auto& [mode, mode_args] : modes) {
    for (const auto& [option_args, goes_with] : options) {
      std::vector<std::string> args = mode_args;
      args.insert(args.end(), option_args.begin(), option_args.end());
      const auto result = parse(args);
      const auto* early = std::get_if<EarlyExit>(&result);
      const bool accepted = early == nullptr || early->code == 0;
      EXPECT_EQ(accepted, goes_with.count(mode) > 0) << option_args.front() << " with " << mode;
      if (!accepted) {
        EXPECT_EQ(early->code, kExitUsage);
        // -s is --screensaver to the messages.
        const std::string named =
            option_args.front() == "-s" ? "--screensaver" : option_args.front();
        EXPECT_NE(early->err.find(named), std::string::npos) << early->err;
      }
    }
    for (const auto& [other, other_args] : modes) {
      if (other == mode || other == "interactive" || mode == "interactive") {
        continue;
      }
      std::vector<std::string> args = mode_args;
      args.insert(args.end(), other_args.begin(), other_args.end());
      const auto both = std::get<EarlyExit>(parse(args));
      EXPECT_EQ(both.code, kExitUsage) << mode << " " << other;
      EXPECT_NE(both.err.find("are separate modes; choose one"), std::string::npos) << both.err;
    }
    // Nothing but options: a stray word is refused whatever the mode.
    std::vector<std::string> stray = mode_args;
    stray.emplace_back("extra");
    const auto refused = std::get<EarlyExit>(parse(stray));
    EXPECT_EQ(refused.code, kExitUsage) << mode;
    EXPECT_NE(refused.err.find("'extra'"), std::string::npos) << refused.err;
  }
}

TEST(ValueParsers, AreStrict) {
  EXPECT_EQ(parse_number("2.5", "--x"), 2.5);
  EXPECT_EQ(parse_number("-1e-3", "--x"), -1e-3);
  EXPECT_THROW(parse_number(" 2", "--x"), InputError);
  EXPECT_THROW(parse_number("2 ", "--x"), InputError);
  EXPECT_THROW(parse_number("0x10", "--x"), InputError);
  EXPECT_EQ(parse_integer("42", "--x"), 42);
  EXPECT_THROW(parse_integer("+", "--x"), InputError);
  EXPECT_EQ(parse_numbers("1,2,3", 3, "--x"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(parse_dimensions("80x24", "--x", "1x2"), std::make_pair(80, 24));
  EXPECT_EQ(parse_dimensions("80X24", "--x", "1x2"), std::make_pair(80, 24));
  EXPECT_THROW(parse_dimensions("80x24x1", "--x", "1x2"), InputError);
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

TEST(Printable, EscapesWhatWouldBreakTheLineOrReachTheTerminal) {
  EXPECT_EQ(printable("plain text, 2.5"), "plain text, 2.5");
  EXPECT_EQ(printable("2\n3"), "2\\x0a3");
  EXPECT_EQ(printable("\x1b[2Jred\r"), "\\x1b[2Jred\\x0d");
  EXPECT_EQ(printable("\x7f"), "\\x7f");
  EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x96\x91"), "caf\xc3\xa9 \xe2\x96\x91");  // UTF-8 kept
  EXPECT_EQ(printable("\xc2\x9b"), "\\xc2\\x9b");                                // C1 CSI
  EXPECT_EQ(printable("\xff\xc3"), "\\xff\\xc3");                                // not UTF-8
  // Not UTF-8 either: an overlong '/', a surrogate, a code point past U+10FFFF.
  EXPECT_EQ(printable("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
  // Invisible, or turning the line around: a zero-width space, a right-to-left override, a
  // byte order mark, a tag character.
  EXPECT_EQ(printable("\xe2\x80\x8bice"), "\\u200bice");
  EXPECT_EQ(printable(std::string("ic\xe2\x80\xae") + "e"), "ic\\u202ee");
  EXPECT_EQ(printable("\xef\xbb\xbfx"), "\\ufeffx");
  EXPECT_EQ(printable("\xf3\xa0\x80\x81"), "\\ue0001");
  EXPECT_EQ(printable("\xf0\x9f\x8d\xa9"), "\xf0\x9f\x8d\xa9");  // a doughnut, kept
}

std::string repeated(const std::string& text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) {
    out += text;
  }
  return out;
}

TEST(Printable, ALongValueIsQuotedByItsStartAndEnd) {
  EXPECT_EQ(in_quotes(std::string(200, 'x')), "'" + std::string(200, 'x') + "'");
  const std::string long_value = std::string(60000, 'x') + "end";
  EXPECT_EQ(in_quotes(long_value),
            "'" + std::string(120, 'x') + "..." + std::string(57, 'x') + "end' (60003 bytes)");
  // Cut at characters' edges: after 119 bytes of x the 120th byte is inside an e-acute, which
  // is left out whole; after 118 it ends one, which is kept.
  const auto accented = [](int xs) {
    return std::string(static_cast<std::size_t>(xs), 'x') + repeated("\xc3\xa9", 200);
  };
  const std::string thirty = repeated("\xc3\xa9", 30);
  EXPECT_EQ(in_quotes(accented(119)),
            "'" + std::string(119, 'x') + "..." + thirty + "' (519 bytes)");
  EXPECT_EQ(in_quotes(accented(118)),
            "'" + std::string(118, 'x') + "\xc3\xa9..." + thirty + "' (518 bytes)");
  // And at the end: one more byte puts the 60th from the end inside an e-acute.
  EXPECT_EQ(in_quotes(accented(118) + "x"),
            "'" + std::string(118, 'x') + "\xc3\xa9..." + thirty.substr(2) + "x' (519 bytes)");
  // Bytes that are not UTF-8 are shown, cut at most three bytes from where they would be.
  EXPECT_EQ(in_quotes(std::string(300, '\x80')),
            "'" + repeated("\\x80", 117) + "..." + repeated("\\x80", 57) + "' (300 bytes)");
  // Every message that quotes a value stays a line a person reads.
  const auto early = std::get<EarlyExit>(parse({"--rates", std::string(50000, '1')}));
  EXPECT_LT(early.err.size(), 400U) << early.err.substr(0, 400);
}

TEST(Utf8, OneCharacterAtATimeAndWhereItGoesWrong) {
  const Utf8Character doughnut = utf8_character_at("x\xf0\x9f\x8d\xa9", 1);
  EXPECT_EQ(doughnut.length, 4U);
  EXPECT_EQ(doughnut.code_point, U'\U0001F369');
  EXPECT_EQ(utf8_character_at("\xc3\xa9", 0).code_point, U'\u00e9');
  // The first byte at fault: a missing continuation byte, else the lead.
  EXPECT_EQ(utf8_character_at("a\xe2\x96x", 1).bad, 3U);
  for (const char* text :
       {"\xe2\x96", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xc1\xbf"}) {
    const Utf8Character character = utf8_character_at(text, 0);
    EXPECT_EQ(character.length, 0U) << text;
    EXPECT_EQ(character.bad, 0U) << text;
  }
  EXPECT_EQ(utf8_length(0x9BU), 0U);  // a continuation byte starts nothing
  EXPECT_TRUE(is_control(U'\u009b'));
  EXPECT_FALSE(is_control(U'\u00a0'));
}

TEST(Options, EchoedValuesCannotBreakTheLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--radius", "2\n3"},
        std::vector<std::string>{"--projection", "\x1b[2J\x1b[31mred"},
        std::vector<std::string>{"--bogus\nx"}}) {
    const auto early = std::get<EarlyExit>(parse(args));
    EXPECT_EQ(early.err.find('\n'), early.err.size() - 1) << early.err;
    EXPECT_EQ(early.err.find('\x1b'), std::string::npos) << early.err;
  }
}

TEST(Options, SpeedAndTour) {
  const Options options = parse_ok({"--speed", "9", "--tour", "45", "-s"});
  EXPECT_EQ(options.start.speed, 9);
  EXPECT_EQ(options.tour, 45);
  EXPECT_EQ(parse_ok({"--speed", "1"}).start.speed, 1);
  EXPECT_EQ(parse_ok({"--tour", "3600"}).tour, 3600);
}

TEST(Options, RangesReadAsWholeNumbers) {
  const auto early = std::get<EarlyExit>(parse({"--dump", "--frames", "0"}));
  EXPECT_NE(early.err.find("use 1 to 10000000"), std::string::npos) << early.err;
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

TEST(Options, AMistypedOptionGetsASuggestion) {
  const auto early = std::get<EarlyExit>(parse({"--rate", "1,2,3"}));
  EXPECT_NE(early.err.find("unknown option '--rate'; did you mean --rates?"), std::string::npos)
      << early.err;
  const auto swapped = std::get<EarlyExit>(parse({"--radisu", "3"}));
  EXPECT_NE(swapped.err.find("did you mean --radius?"), std::string::npos) << swapped.err;
  const auto short_swap = std::get<EarlyExit>(parse({"--fsp", "3"}));
  EXPECT_NE(short_swap.err.find("did you mean --fps?"), std::string::npos) << short_swap.err;
  for (const char* far : {"--frobnicate", "--foo"}) {
    const auto early_far = std::get<EarlyExit>(parse({far}));
    EXPECT_EQ(early_far.err.find("did you mean"), std::string::npos) << early_far.err;
  }
}

TEST(Options, AShortOptionInTheWrongCaseGetsASuggestion) {
  // -S is tty-clock's and cbonsai's screensaver flag.
  const auto capital = std::get<EarlyExit>(parse({"-S"}));
  EXPECT_NE(capital.err.find("unknown option '-S'; did you mean -s (--screensaver)?"),
            std::string::npos)
      << capital.err;
  const auto lower = std::get<EarlyExit>(parse({"-V"}));
  EXPECT_EQ(lower.err.find("did you mean"), std::string::npos) << "no -v either: " << lower.err;
}

TEST(Options, AListWrittenWithSpacesIsExplained) {
  const auto early = std::get<EarlyExit>(parse({"--rates", "1", "2", "3"}));
  EXPECT_NE(early.err.find("unexpected argument '2'"), std::string::npos) << early.err;
  EXPECT_NE(early.err.find("lists take commas"), std::string::npos) << early.err;
}

// The options name the model file; the run that draws reads it (load_model), before it starts.
TEST(Options, AModelFileIsNamedByTheOptionsAndReadByTheRun) {
  const std::string gem = std::string(DONUT_SOURCE_DIR) + "/assets/models/gem.obj";
  EXPECT_EQ(load_model(parse_ok({})).mesh, nullptr);
  const Options options = parse_ok({"--model", gem, "--dump"});
  EXPECT_EQ(options.model, gem);
  EXPECT_EQ(options.start.shape, surface_table().size()) << "it starts on the model's row";
  EXPECT_TRUE(options.shape_pinned);
  const LoadedMesh loaded = load_model(options);
  ASSERT_NE(loaded.mesh, nullptr);
  EXPECT_GT(loaded.mesh->triangles.size(), 10U);
  EXPECT_EQ(loaded.name, "gem.obj");
  // --shape on the command line chooses the start instead; the model is still in the cycle.
  EXPECT_EQ(parse_ok({"--model", gem, "--shape", "knot"}).start.shape, *find_surface("knot"));
  EXPECT_FALSE(parse_ok({}).shape_pinned);
  EXPECT_TRUE(parse_ok({"--shape", "sphere"}).shape_pinned);
  // --print-config only names it.
  const Options printing = parse_ok({"--model", gem, "--print-config"});
  EXPECT_NE(printing.printed_config->find("model = "), std::string::npos)
      << *printing.printed_config;
  // A bad one parses (the parser reads no model) and is a usage error naming it when read.
  const testing::TempDir directory;
  const std::string empty = directory.write("empty.stl", "").string();
  const Options bad = parse_ok({"--model", empty, "--dump"});
  EXPECT_EQ(testing::error_of([&] { load_model(bad); }), "model file '" + empty + "': is empty");
}

TEST(Options, ShadowsOnOrOffOrElseThePaletteDecides) {
  EXPECT_FALSE(parse_ok({}).start.shadows.has_value());
  EXPECT_EQ(parse_ok({"--shadows", "on"}).start.shadows, std::optional<bool>(true));
  EXPECT_EQ(parse_ok({"--shadows=off"}).start.shadows, std::optional<bool>(false));
  const auto early = std::get<EarlyExit>(parse({"--shadows", "yes"}));
  EXPECT_NE(early.err.find("--shadows 'yes' is unknown; use on or off"), std::string::npos)
      << early.err;
}

TEST(Options, ARepeatedOptionTakesTheLastValue) {
  EXPECT_EQ(parse_ok({"--radius", "2", "--radius", "3"}).start.major_radius, 3.0);
  EXPECT_EQ(parse_ok({"--samples", "90X315"}).start.samples, (SampleCounts{90, 315}));
}

}  // namespace
}  // namespace donut

namespace donut {
namespace {

// Every field of `options`, doubles exactly, so that two parses can be compared whole.
std::string fingerprint(const Options& options) {
  std::ostringstream out;
  out << std::hexfloat;
  const DonutState& start = options.start;
  out << start.angles.alpha << ' ' << start.angles.beta << ' ' << start.angles.gamma << ' '
      << start.rates.alpha << ' ' << start.rates.beta << ' ' << start.rates.gamma << ' '
      << start.major_radius << ' ' << start.shape << ' ' << start.shape_values[start.shape][0]
      << ' ' << start.density << ' '
      << (start.samples
              ? std::to_string(start.samples->theta) + "x" + std::to_string(start.samples->phi)
              : "auto")
      << ' ' << static_cast<int>(start.projection) << ' ' << start.toward_light.x << ' '
      << start.toward_light.y << ' ' << start.toward_light.z << ' ' << start.light << ' '
      << (start.ambient ? *start.ambient : -1.0) << ' ' << start.specular << ' '
      << (start.shadows ? static_cast<int>(*start.shadows) : -1) << ' '
      << static_cast<int>(start.mode) << ' ' << start.ramp << ' ' << start.palette << ' '
      << start.paused << ' ' << start.speed << " ramp=" << options.ramp << ' ' << options.fps << ' '
      << options.cell_aspect << ' ' << options.status_line << ' ' << options.mouse << ' '
      << options.screensaver << ' ' << options.run << ' ' << options.frames << ' '
      << options.benchmark_frames.value_or(0) << ' ' << options.width << 'x' << options.height
      << " log=" << options.frame_log << " record=" << options.record
      << " model=" << options.model;  // (shape_pinned aside: --shape torus pins the tour)
  return out.str();
}

std::variant<Options, EarlyExit> parse_in(const OptionEnvironment& environment,
                                          std::vector<std::string> args) {
  args.insert(args.begin(), "donut-tui");
  return parse_command_line(args, environment);
}

// The config file a test writes, and the environment that points to it.
struct ConfigHome {
  testing::TempDir home;
  OptionEnvironment environment;

  explicit ConfigHome(const std::string& content) {
    std::filesystem::create_directories(home.path() / "donut-tui");
    home.write("donut-tui/config.toml", content);
    environment.xdg_config_home = home.path().string();
  }
  std::string path() const { return (home.path() / "donut-tui" / "config.toml").string(); }
};

// --radius and --shape torus:R= set the same R: both on the command line is an error (above);
// one in the file and the other on the command line, the command line's wins.
TEST(ConfigFile, TheCommandLinesRadiusWinsOverTheFilesAndTheOtherWay) {
  const ConfigHome shape("shape = \"torus:R=3,r=0.5\"\n");
  const auto radius_wins = std::get<Options>(parse_in(shape.environment, {"--radius", "4"}));
  EXPECT_EQ(radius_wins.start.major_radius, 4.0);
  EXPECT_EQ(radius_wins.start.shape_values[0][1], 0.5) << "the file's other parameters stay";
  const ConfigHome radius("radius = 3\n");
  const auto shape_wins = std::get<Options>(parse_in(radius.environment, {"--shape", "torus:R=5"}));
  EXPECT_EQ(shape_wins.start.major_radius, 5.0);
  EXPECT_EQ(parse_ok({"--shape", "knot:p=3,q=5"}).start.shape_values[*find_surface("knot")][0],
            3.0);
}

TEST(ConfigFile, SetsTheSettingsAndTheCommandLineOverridesThem) {
  const ConfigHome config(
      "# a comment\n"
      "\n"
      "radius = 3.5\n"
      "rates = [0.5, -1, 2]   # an array\n"
      "angles = \"1,2,3\"\n"
      "colour = \"ice\"\n"
      "mode = 'braille'\n"
      "paused = true\n"
      "no-mouse = true\n"
      "\"fps\" = 60\n");
  const auto parsed = parse_in(config.environment, {});
  ASSERT_TRUE(std::holds_alternative<Options>(parsed)) << std::get<EarlyExit>(parsed).err;
  const Options& options = std::get<Options>(parsed);
  EXPECT_EQ(options.start.major_radius, 3.5);
  EXPECT_EQ(options.start.rates, (AngularRates{0.5, -1, 2}));
  EXPECT_EQ(options.start.angles, (EulerAngles{1, 2, 3}));
  EXPECT_EQ(options.start.palette, find_palette("ice"));
  EXPECT_EQ(options.start.mode, RenderMode::Braille);
  EXPECT_TRUE(options.start.paused);
  EXPECT_FALSE(options.mouse);
  EXPECT_EQ(options.fps, 60);

  const Options overridden = std::get<Options>(
      parse_in(config.environment, {"--radius", "2", "--color", "off", "--paused=false"}));
  EXPECT_EQ(overridden.start.major_radius, 2.0);
  EXPECT_EQ(overridden.start.palette, kPaletteOff);
  EXPECT_FALSE(overridden.start.paused);
  EXPECT_EQ(overridden.fps, 60) << "what the command line leaves alone stays the file's";
}

TEST(ConfigFile, IsFoundWhereTheXdgSpecSays) {
  const ConfigHome config("radius = 4\n");
  const auto radius = [](const OptionEnvironment& environment) {
    return std::get<Options>(parse_in(environment, {})).start.major_radius;
  };
  EXPECT_EQ(radius(config.environment), 4.0);
  // Under $HOME/.config when XDG_CONFIG_HOME is unset, empty or relative.
  testing::TempDir home;
  std::filesystem::create_directories(home.path() / ".config" / "donut-tui");
  home.write(".config/donut-tui/config.toml", "radius = 5\n");
  for (const std::string& xdg : {std::string(), std::string("relative/config")}) {
    OptionEnvironment environment;
    environment.xdg_config_home = xdg;
    environment.home = home.path().string();
    EXPECT_EQ(radius(environment), 5.0) << "XDG_CONFIG_HOME='" << xdg << "'";
  }
  // XDG_CONFIG_HOME wins over HOME; a missing default file is no error; nothing without either.
  OptionEnvironment both = config.environment;
  both.home = home.path().string();
  EXPECT_EQ(radius(both), 4.0);
  OptionEnvironment empty_xdg;
  empty_xdg.xdg_config_home = (home.path() / "nothing-here").string();
  EXPECT_EQ(radius(empty_xdg), 2.0);
  EXPECT_EQ(radius({}), 2.0);
}

TEST(ConfigFile, ConfigNamesAnotherFileWhichMustExist) {
  const ConfigHome config("radius = 4\n");
  testing::TempDir directory;
  const std::string other = directory.write("other.toml", "radius = 6\n").string();
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--config", other})).start.major_radius,
            6.0)
      << "instead of the default file, not on top of it";
  const std::string missing = (directory.path() / "missing.toml").string();
  const auto refused = std::get<EarlyExit>(parse_in(config.environment, {"--config", missing}));
  EXPECT_EQ(refused.code, kExitUsage);
  EXPECT_EQ(refused.err, "donut-tui: config file '" + missing + "': No such file or directory\n");
  const auto directory_refused =
      std::get<EarlyExit>(parse_in({}, {"--config", directory.path().string()}));
  EXPECT_NE(directory_refused.err.find("is a directory"), std::string::npos)
      << directory_refused.err;
  EXPECT_NE(std::get<EarlyExit>(parse_in({}, {"--config", ""})).err.find("--config needs a file"),
            std::string::npos);
}

// The default config file is no error only when it is not there: one that cannot be looked at is
// an error naming it, as --config's is.
TEST(ConfigFile, TheDefaultOneThatCannotBeLookedAtIsAnError) {
  EXPECT_TRUE(names_no_file(ENOENT));
  EXPECT_TRUE(names_no_file(ENOTDIR));  // ~/.config is a file
  EXPECT_FALSE(names_no_file(EACCES));
  EXPECT_FALSE(names_no_file(ELOOP));
  EXPECT_FALSE(names_no_file(ENAMETOOLONG));
  testing::TempDir home;
  std::filesystem::create_directory_symlink(home.path() / "loop", home.path() / "loop");
  OptionEnvironment looped;
  looped.xdg_config_home = (home.path() / "loop").string();
  const auto refused = parse_in(looped, {});
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(refused)) << "a loop of links taken for no file";
  EXPECT_EQ(std::get<EarlyExit>(refused).err,
            "donut-tui: config file '" + (home.path() / "loop/donut-tui/config.toml").string() +
                "': Too many levels of symbolic links\n");
}

// A config file in a directory the user may not search: "Permission denied", naming it. Root
// searches any directory, so as root the check runs in a child process that is user nobody.
TEST(ConfigFile, TheDefaultOneInADirectoryThatMayNotBeSearchedIsAnError) {
  const ConfigHome config("radius = 4\n");
  const std::filesystem::path locked = config.home.path() / "donut-tui";
  std::filesystem::permissions(config.home.path(), std::filesystem::perms::owner_all |
                                                       std::filesystem::perms::group_exec |
                                                       std::filesystem::perms::others_exec);
  std::filesystem::permissions(locked, std::filesystem::perms::owner_read |
                                           std::filesystem::perms::group_read |
                                           std::filesystem::perms::others_read);
  std::string said;
  try {
    said = testing::said_as_nobody([&] {
      const auto parsed = parse_in(config.environment, {});
      return std::holds_alternative<EarlyExit>(parsed)
                 ? std::get<EarlyExit>(parsed).err
                 : "accepted, R " + std::to_string(std::get<Options>(parsed).start.major_radius);
    });
  } catch (const std::runtime_error& failed) {
    said = failed.what();
  }
  std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
  EXPECT_EQ(said, "donut-tui: config file '" + config.path() + "': Permission denied\n");
}

TEST(ConfigFile, HelpAndVersionReadNone) {
  const ConfigHome broken("this is not a config file\n");
  for (const char* mode : {"--help", "--version"}) {
    const auto early = std::get<EarlyExit>(parse_in(broken.environment, {mode}));
    EXPECT_EQ(early.code, 0) << mode << ": " << early.err;
  }
  const auto listed = parse_in(broken.environment, {"--list-ramps"});
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(listed)) << "every other mode reads it";
  EXPECT_NE(std::get<EarlyExit>(listed).err.find("line 1"), std::string::npos);
}

TEST(ConfigFile, NoColorTurnsOffTheFilesColourButNotTheCommandLines) {
  ConfigHome config("colour = \"amber\"\n");
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {})).start.palette,
            find_palette("amber"));
  config.environment.no_color = true;
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {})).start.palette, kPaletteOff);
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--colour", "ice"})).start.palette,
            find_palette("ice"));
  OptionEnvironment no_file;
  no_file.no_color = true;
  EXPECT_EQ(std::get<Options>(parse_in(no_file, {"--color", "gray"})).start.palette,
            find_palette("gray"));
}

// --dump's text goes to files and pipes: coloured only when its command line asks, whatever the
// config file says; the interactive run takes the file's colour.
TEST(ConfigFile, DumpTakesNoColourFromTheFile) {
  const ConfigHome config("colour = \"ice\"\n");
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--dump"})).start.palette, kPaletteOff);
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--dump", "--colour", "amber"}))
                .start.palette,
            find_palette("amber"));
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {})).start.palette, find_palette("ice"));
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--benchmark", "1"})).start.palette,
            find_palette("ice"));
  const std::string printed_colour =
      std::get<Options>(parse_in(config.environment, {"--print-config"}))
          .printed_config.value_or("");
  EXPECT_NE(printed_colour.find("\ncolour = \"ice\"\n"), std::string::npos) << printed_colour;
}

// A look in the config file brings colour as colour = "..." does: none under NO_COLOR, none in
// --dump unless the command line asks for colour.
TEST(ConfigFile, ALookFromTheFileKeepsToNoColorAndDumpsPlainRule) {
  ConfigHome config("look = \"glacier\"\n");
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {})).start.palette, find_palette("ice"));
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--dump"})).start.palette, kPaletteOff);
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--dump", "--colour", "amber"}))
                .start.palette,
            find_palette("amber"));
  EXPECT_EQ(
      std::get<Options>(parse_in(config.environment, {"--dump", "--look", "ember"})).start.palette,
      find_palette("fire"));
  config.environment.no_color = true;
  const Options plain = std::get<Options>(parse_in(config.environment, {}));
  EXPECT_EQ(plain.start.palette, kPaletteOff);
  EXPECT_EQ(plain.start.mode, RenderMode::Quadrant) << "the rest of the look stays";
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--colour", "green"})).start.palette,
            find_palette("green"));
}

// --palette is in place of --colour's palette but not of --colour off, which is monochrome; the
// command line's wins over the config file's.
TEST(Options, ColourOffIsMonochromeWhateverThePalette) {
  const auto palette_of = [](const OptionEnvironment& environment, std::vector<std::string> args) {
    return colour_palettes().at(std::get<Options>(parse_in(environment, args)).start.palette).name;
  };
  const OptionEnvironment none;
  EXPECT_EQ(palette_of(none, {"--palette", "#000000,#ffffff", "--colour", "off"}), "off");
  EXPECT_EQ(palette_of(none, {"--colour", "off", "--palette", "#000000,#ffffff"}), "off");
  EXPECT_EQ(palette_of(none, {"--colour", "ice", "--palette", "#000000,#ffffff"}), kCustomPalette);
  const ConfigHome file_palette("palette = [\"#201000\", \"#ffffe0\"]\n");
  EXPECT_EQ(palette_of(file_palette.environment, {"--colour", "off"}), "off");
  EXPECT_EQ(palette_of(file_palette.environment, {"--colour", "ice"}), "ice");
  EXPECT_EQ(palette_of(file_palette.environment, {}), kCustomPalette);
  const ConfigHome file_off("colour = \"off\"\n");
  EXPECT_EQ(palette_of(file_off.environment, {"--palette", "#000000,#ffffff"}), kCustomPalette);
}

// --help and the man page say what the picture is coloured by without --colour.
TEST(Options, HelpSaysTheRealDefaultColour) {
  const OptionRow* colour = find_option("--colour");
  ASSERT_NE(colour, nullptr);
  EXPECT_EQ(colour->default_value, "");
  const std::string help = std::get<EarlyExit>(parse({"--help"})).out;
  EXPECT_NE(help.find("[fire where the terminal has 256 colours and NO_COLOR is unset, else off]"),
            std::string::npos)
      << help;
  EXPECT_EQ(help.find("NAME [off]"), std::string::npos) << help;
}

TEST(ConfigFile, RecordAndFrameLogNeverOverwriteAFileReadOrEachOther) {
  const ConfigHome config("radius = 3\n");
  const std::string other = (config.home.path() / "run.cast").string();
  const auto refused = [&](std::vector<std::string> args, const std::string& said) {
    const auto parsed = parse_in(config.environment, args);
    ASSERT_TRUE(std::holds_alternative<EarlyExit>(parsed)) << args.back();
    const EarlyExit& early = std::get<EarlyExit>(parsed);
    EXPECT_EQ(early.code, kExitUsage);
    EXPECT_NE(early.err.find(said), std::string::npos) << early.err;
  };
  refused({"--record", config.path()}, "' is the config file, which it would overwrite");
  refused({"--frame-log", config.home.path().string() + "/donut-tui/../donut-tui/config.toml"},
          "' is the config file");
  refused({"--record", other, "--frame-log", other},
          "--frame-log '" + other + "' is the --record file");
  // Relative paths, before either file exists: "n2" and "sub/../n2" are one file.
  std::filesystem::create_directory(config.home.path() / "sub");
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(config.home.path());
  refused({"--record", "n2", "--frame-log", "sub/../n2"}, "' is the --record file");
  refused({"--record", (config.home.path() / "n2").string(), "--frame-log", "n2"},
          "' is the --record file");
  std::filesystem::current_path(previous);
  // Through a symbolic link to a directory, before either file exists.
  std::filesystem::create_directory(config.home.path() / "real");
  std::filesystem::create_directory_symlink(config.home.path() / "real",
                                            config.home.path() / "link");
  refused({"--record", (config.home.path() / "real" / "x.cast").string(), "--frame-log",
           (config.home.path() / "link" / "x.cast").string()},
          "' is the --record file");
  EXPECT_TRUE(std::holds_alternative<Options>(
      parse_in(config.environment, {"--record", other, "--frame-log", other + ".log"})));
}

TEST(ConfigFile, AMistypedKeyGetsTheSuggestionAnOptionWould) {
  const ConfigHome config("mdoe = \"half\"\n");
  const auto parsed = parse_in(config.environment, {});
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(parsed));
  const std::string& err = std::get<EarlyExit>(parsed).err;
  EXPECT_NE(err.find("unknown key 'mdoe'; did you mean mode?"), std::string::npos) << err;
}

TEST(ConfigFile, ANulInAValueIsShownNotCutShort) {
  const ConfigHome config(std::string("radius = 3\0\n", 12));
  const auto parsed = parse_in(config.environment, {});
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(parsed));
  const std::string& err = std::get<EarlyExit>(parsed).err;
  EXPECT_NE(err.find("line 1: a number that is not one (found '\\u0000')"), std::string::npos)
      << err;
  EXPECT_EQ(err.find('\0'), std::string::npos);
}

// toml++'s own wording names its parser's workings: every message is the project's, and an
// inline table is called one, not a section.
TEST(ConfigFile, SyntaxErrorsAreSaidInTheProjectsWords) {
  const std::pair<std::string, std::string> cases[] = {
      {"rates = " + std::string(300, '['), "line 1: arrays nested too deep; "},
      {"mode = { name = \"half\" }\n", "line 1: 'mode' is an inline table ({...})"},
      {"radius 3\n", "line 1: a key without = and a value after it (found '3'); write key = value"},
      {"a = 1\na = 2\n", "line 2: a key set twice; keep one"},
      {"rates = [1,\n0, 0\n", "line 2: the file ends inside a value; close its quotes"},
      {"fps = 1__0\n", "line 1: an underscore out of place in a number"},
      {"fps = 07\n", "line 1: a number with a leading zero"},
      {"mode = \"\\q\"\n", "line 1: an escape no TOML string has"},
      {"fps = 3 4\n", "line 1: more after the value on its line"},
      {"= 3\n", "line 1: a line that is not key = value"},
  };
  for (const auto& [content, says] : cases) {
    try {
      parse_config(content, "F");
      ADD_FAILURE() << "accepted: " << content;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("config file 'F', ", 0), 0U) << message;
      EXPECT_NE(message.find(says), std::string::npos) << message;
      for (const char* jargon : {"section", "Error while", "exceeded", "key-value pair",
                                 "value-terminator", "encountered"}) {
        EXPECT_EQ(message.find(jargon), std::string::npos) << jargon << " in " << message;
      }
    }
  }
}

TEST(Options, DumpColoursAre24BitWhenColortermSaysSo) {
  OptionEnvironment environment;
  EXPECT_EQ(std::get<Options>(parse_in(environment, {})).dump_depth, ColourDepth::Indexed);
  environment.direct_colour = true;
  EXPECT_EQ(std::get<Options>(parse_in(environment, {})).dump_depth, ColourDepth::Direct);
}

TEST(ConfigFile, SamplesAndDensityFromTheCommandLineDropTheOtherFromTheFile) {
  const ConfigHome samples("samples = \"90x90\"\n");
  const Options density = std::get<Options>(parse_in(samples.environment, {"--density", "2"}));
  EXPECT_FALSE(density.start.samples);
  EXPECT_EQ(density.start.density, 2.0);
  const ConfigHome dense("density = 2\n");
  const Options counts = std::get<Options>(parse_in(dense.environment, {"--samples", "90x90"}));
  EXPECT_EQ(counts.start.samples, (SampleCounts{90, 90}));
  EXPECT_EQ(counts.start.density, 1.0);
}

TEST(ConfigFile, ARelativeRampFileIsNextToIt) {
  const ConfigHome config("ramp = \"mine.ramp\"\n");
  const std::string expected =
      (std::filesystem::path(config.path()).parent_path() / "mine.ramp").string();
  const Options options = std::get<Options>(parse_in(config.environment, {}));
  EXPECT_EQ(options.ramp, expected);
  EXPECT_EQ(options.ramp_origin, "config file '" + config.path() + "', line 1: ramp");
  const ConfigHome named("ramp = \"smooth\"\n");
  EXPECT_EQ(std::get<Options>(parse_in(named.environment, {})).ramp, "smooth");
}

struct BadConfig {
  std::string content;
  std::string expected;  // the message after "config file 'PATH', "
};

void PrintTo(const BadConfig& config, std::ostream* out) {
  *out << printable(config.content);
}

class BadConfigFiles : public ::testing::TestWithParam<BadConfig> {};

TEST_P(BadConfigFiles, AreRefusedNamingTheFileAndTheLine) {
  const ConfigHome config(GetParam().content);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, std::vector<std::string>{"--dump"},
        std::vector<std::string>{"--print-config"}}) {
    const auto result = parse_in(config.environment, args);
    ASSERT_TRUE(std::holds_alternative<EarlyExit>(result)) << "accepted";
    const auto& early = std::get<EarlyExit>(result);
    EXPECT_EQ(early.code, kExitUsage);
    EXPECT_TRUE(early.out.empty());
    EXPECT_EQ(early.err,
              "donut-tui: config file '" + config.path() + "', " + GetParam().expected + "\n");
  }
}

// What the messages about a value TOML cannot read say to do.
const std::string kValueHint =
    "; a text goes in quotes (ramp = \"my ramp\"), a flag is true or false";

INSTANTIATE_TEST_SUITE_P(
    Table, BadConfigFiles,
    ::testing::Values(
        BadConfig{"radius = 3\nradus = 4\n",
                  "line 2: unknown key 'radus'; did you mean radius? (donut-tui --print-config "
                  "lists the keys)"},
        BadConfig{"frobnicate = 1\n",
                  "line 1: unknown key 'frobnicate' (donut-tui --print-config lists the keys)"},
        BadConfig{"\n\nradius 3\n",
                  "line 3: a key without = and a value after it (found '3'); write key = value"},
        BadConfig{"paused\n",
                  "line 1: a key without = and a value after it (found '\\n'); write key = value"},
        BadConfig{"= 3\n",
                  "line 1: a line that is not key = value (found '='); a key is letters, digits, - "
                  "and _, or text in quotes"},
        BadConfig{"--radius = 3\n",
                  "line 1: unknown key '--radius'; keys are option names without the dashes: "
                  "radius"},
        BadConfig{"# a section\n[donut]\nradius = 3\n",
                  "line 2: sections ([...]) and dotted keys are not used; write every key = "
                  "value at the top level"},
        BadConfig{"mode.x = 1\n",
                  "line 1: sections ([...]) and dotted keys are not used; write every key = "
                  "value at the top level"},
        BadConfig{"radius = 3\rmode = \"half\"\r",
                  "line 1: a carriage return without a line feed after it; TOML lines end in LF "
                  "or CR LF (tr '\\r' '\\n' converts a file from old Mac line ends)"},
        BadConfig{"radius = 3\nfps = 30\rmode = \"half\"\r",
                  "line 2: a carriage return without a line feed after it; TOML lines end in LF "
                  "or CR LF (tr '\\r' '\\n' converts a file from old Mac line ends)"},
        BadConfig{"mode = 3\n", "line 1: mode expects a text in quotes, got the number 3"},
        BadConfig{"radius = \"3\"\n", "line 1: radius expects a number, got the string '3'"},
        BadConfig{"paused = \"true\"\n",
                  "line 1: paused expects true or false, got the string 'true'"},
        BadConfig{"paused = 1\n", "line 1: paused expects true or false, got the number 1"},
        BadConfig{"rates = [1, \"a\", 2]\n",
                  "line 1: rates expects numbers in its array, like [1, 0.5, 0], got the string "
                  "'a'"},
        BadConfig{"light = 1979-05-27\n",
                  "line 1: light expects an array of numbers or a name in quotes, got a date or "
                  "time"},
        BadConfig{"ramp = \"a\\u0000b\"\n",
                  "line 1: ramp 'a\\x00b' has a NUL character; remove it"},
        BadConfig{"fps = inf\n", "line 1: fps expects a whole number, got 'inf'"},
        BadConfig{"radius = nan\n", "line 1: radius expects a finite number, got 'nan'"},
        BadConfig{"# fine\nradius = 0\n", "line 2: radius 0 is out of range; use 1 to 10"},
        BadConfig{"fps = 30.5\n", "line 1: fps expects a whole number, got '30.5'"},
        BadConfig{"rates = [1, 2]\n",
                  "line 1: rates expects 3 comma-separated numbers like 1,0.5,0, got '1,2'"},
        BadConfig{"colour = \"plaid\"\n",
                  "line 1: colour 'plaid' is unknown; use one of off, gray, amber, ice, fire, "
                  "green, ansi"},
        BadConfig{"color = \"plaid\"\n",
                  "line 1: colour 'plaid' is unknown; use one of off, gray, amber, ice, fire, "
                  "green, ansi"},
        BadConfig{"paused = yes\n", "line 1: a value of no kind TOML knows" + kValueHint},
        BadConfig{"light = [0, 0, 0]\n",
                  "line 1: light 0,0,0 has no direction; give a non-zero X,Y,Z"},
        BadConfig{"radius = 3\n\nradius = 4\n", "line 3: a key set twice; keep one"},
        BadConfig{"colour = \"ice\"\ncolor = \"gray\"\n",
                  "line 2: 'color' is set twice (first on line 1); keep one"},
        BadConfig{"dump = true\n",
                  "line 1: 'dump' cannot be set in a config file; give --dump on the command line"},
        BadConfig{"frame-log = \"f.log\"\n",
                  "line 1: 'frame-log' cannot be set in a config file; give --frame-log on the "
                  "command line"},
        BadConfig{"config = \"other.toml\"\n",
                  "line 1: 'config' cannot be set in a config file; give --config on the command "
                  "line"},
        BadConfig{"screensaver = true\n",
                  "line 1: 'screensaver' cannot be set in a config file; give --screensaver on "
                  "the command line"},
        BadConfig{"radius =\n",
                  "line 1: a key with no value after its = (found '\\n'); write key = value"},
        BadConfig{"radius = # nothing\n",
                  "line 1: a key with no value after its = (found '#'); write key = value"},
        BadConfig{"rates = []\n",
                  "line 1: rates expects 3 comma-separated numbers like 1,0.5,0, got ''"},
        BadConfig{"ramp = my ramp\n", "line 1: a value of no kind TOML knows" + kValueHint},
        BadConfig{"samples = \"90x90\"\ndensity = 2\n",
                  "line 1: samples sets the counts exactly; leave out density"}));

// What TOML allows is read as TOML says: escapes, digit separators, signs, other bases, the other
// kinds of string, arrays over several lines, a '#' within quotes.
TEST(ConfigFile, ReadsWhatTomlAllows) {
  const ConfigHome config(
      "mode = \"h\\u0061lf\"\n"
      "ramp = \"a\\\\b#1.ramp\"\n"
      "fps = 1_0\n"
      "radius = +3\n"
      "colour = \"\"\"ice\"\"\"\n"
      "projection = '''orthographic'''\n"
      "rates = [\n  1, # x\n  0.5,\n  -0.25,\n]\n"
      "samples = \"90x90\" # counts\n"
      "'cell-aspect' = 2.5e0\n");
  const auto parsed = parse_in(config.environment, {});
  ASSERT_TRUE(std::holds_alternative<Options>(parsed)) << std::get<EarlyExit>(parsed).err;
  const Options& options = std::get<Options>(parsed);
  EXPECT_EQ(options.start.mode, RenderMode::Half);
  EXPECT_EQ(options.ramp,
            (std::filesystem::path(config.path()).parent_path() / "a\\b#1.ramp").string());
  EXPECT_EQ(options.fps, 10);
  EXPECT_EQ(options.start.major_radius, 3.0);
  EXPECT_EQ(options.start.palette, find_palette("ice"));
  EXPECT_EQ(options.start.projection, Projection::Orthographic);
  EXPECT_EQ(options.start.rates, (AngularRates{1, 0.5, -0.25}));
  EXPECT_EQ(options.start.samples, (SampleCounts{90, 90}));
  EXPECT_EQ(options.cell_aspect, 2.5);
  const ConfigHome hex("fps = 0x1E\n");
  EXPECT_EQ(std::get<Options>(parse_in(hex.environment, {})).fps, 30);
  const ConfigHome octal("fps = 0o74\n");
  EXPECT_EQ(std::get<Options>(parse_in(octal.environment, {})).fps, 60);
}

TEST(ConfigFile, AcceptsCrlfAByteOrderMarkAndTrailingComments) {
  const ConfigHome config("\xEF\xBB\xBFradius = 3 # R\r\n\t mode = \"half\"\t\r\n# end\r\n");
  const auto parsed = parse_in(config.environment, {});
  ASSERT_TRUE(std::holds_alternative<Options>(parsed)) << std::get<EarlyExit>(parsed).err;
  EXPECT_EQ(std::get<Options>(parsed).start.major_radius, 3.0);
  EXPECT_EQ(std::get<Options>(parsed).start.mode, RenderMode::Half);
}

// A value for every config key that is not its default: each must survive --print-config.
const std::map<std::string, std::vector<std::string>>& non_defaults() {
  static const std::map<std::string, std::vector<std::string>> values = {
      {"--rates", {"0.5,-1,2", "1e-3,0.35,-10"}},
      {"--angles", {"-1,7,0.25", "0.1,0.2,0.30000000000000004"}},
      {"--speed", {"9", "1", "07"}},
      {"--radius", {"3.25", "1", "9.999999999999998"}},
      {"--shape", {"sphere", "superquadric:e1=0.5,e2=1.5"}},
      {"--density", {"0.5", "0.01"}},
      {"--samples", {"90x315", "4X100000"}},
      {"--ramp",
       {"smooth", "/tmp/some where/mine.ramp", "/tmp/it's.ramp", "/tmp/a#b.ramp",
        "/tmp/\"both'.ramp", "/tmp/back\\slash.ramp", "/tmp/tab\there\x1B[0m.ramp",
        "/tmp/\u00FCn\u00EFcode\u200B.ramp", "/tmp/\\u0061.ramp", "/tmp/c1\u0085.ramp"}},
      {"--fps", {"60", "0240"}},
      {"--cell-aspect", {"2.2", "0.25"}},
      {"--light", {"0,3,-4", "above", "1e-300,1e300,-1", "0,1,-1"}},
      {"--ambient", {"0.2", "0"}},
      {"--specular", {"0.5", "1"}},
      {"--shadows", {"on", "off"}},
      {"--look", {"glacier", "phosphor"}},
      {"--projection", {"orthographic"}},
      {"--mode", {"braille", "half"}},
      {"--colour", {"ice", "grey"}},
      {"--palette", {"#201000,#ff8000,#ffffe0", "#000000,#FFFFFF"}},
      {"--no-hud", {""}},
      {"--paused", {""}},
      {"--no-mouse", {""}},
      {"--model", {std::string(DONUT_SOURCE_DIR) + "/assets/models/gem.obj"}},
  };
  return values;
}

std::string printed(const OptionEnvironment& environment, std::vector<std::string> args) {
  args.emplace_back("--print-config");
  const auto result = parse_in(environment, args);
  if (const auto* early = std::get_if<EarlyExit>(&result)) {
    ADD_FAILURE() << "refused: " << early->err;
    return {};
  }
  return std::get<Options>(result).printed_config.value_or("");
}

TEST(PrintConfig, ReadsBackAsTheSameSettingsForEveryOption) {
  std::size_t keys = 0;
  for (const OptionRow& row : option_table()) {
    if (!row.config_key) {
      continue;
    }
    ++keys;
    const auto values = non_defaults().find(row.long_name());
    ASSERT_NE(values, non_defaults().end()) << row.long_name() << " needs a value in this test";
    for (const std::string& value : values->second) {
      std::vector<std::string> args = {row.long_name()};
      if (row.kind != ValueKind::Flag) {
        args.push_back(value);
      }
      const std::string text = printed({}, args);
      const ConfigHome config(text);
      const Options original = parse_ok(args);
      const auto read_back = parse_in(config.environment, {});
      ASSERT_TRUE(std::holds_alternative<Options>(read_back))
          << std::get<EarlyExit>(read_back).err << "\n"
          << text;
      EXPECT_EQ(fingerprint(std::get<Options>(read_back)), fingerprint(original))
          << row.long_name() << " " << value << "\n"
          << text;
      EXPECT_NE(fingerprint(original), fingerprint(parse_ok({})))
          << row.long_name() << " " << value << " is the default: pick another in this test";
      EXPECT_EQ(printed(config.environment, {}), text) << "printed again, it is the same";
    }
  }
  EXPECT_EQ(keys, non_defaults().size());
}

TEST(PrintConfig, WritesEveryKeySetOrCommentedOutWithItsDefault) {
  const std::string text = printed({}, {"--radius", "3.50", "--rates", "1,0.5,0", "--paused"});
  EXPECT_NE(text.find("\nradius = 3.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nrates = [1, 0.5, 0]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\npaused = true\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n# fps = 30\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n# samples is not set (automatic)\n"), std::string::npos) << text;
  for (const OptionRow& row : option_table()) {
    const std::string key = row.key();
    const bool listed = text.find("\n" + key + " = ") != std::string::npos ||
                        text.find("\n# " + key + " = ") != std::string::npos ||
                        text.find("\n# " + key + " is not set") != std::string::npos;
    EXPECT_EQ(listed, row.config_key) << row.key();
  }
  // All defaults read back as the defaults.
  const ConfigHome defaults(printed({}, {}));
  EXPECT_EQ(fingerprint(std::get<Options>(parse_in(defaults.environment, {}))),
            fingerprint(parse_ok({})));
}

TEST(PrintConfig, StartsFromTheFileAndNotesNoColor) {
  ConfigHome config("radius = 3\ncolour = \"ice\"\n");
  config.environment.no_color = true;
  const std::string text = printed(config.environment, {"--fps", "50"});
  EXPECT_NE(text.find("\nradius = 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nfps = 50\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ncolour = \"ice\"\n# (NO_COLOR is set: no colour while it is)\n"),
            std::string::npos)
      << text;
}

TEST(PrintConfig, WritesARelativeRampPathAsAnAbsoluteOne) {
  const std::string text = printed({}, {"--ramp", "./sub/../mine.ramp"});
  const std::string absolute = (std::filesystem::current_path() / "mine.ramp").string();
  EXPECT_NE(text.find("\nramp = \"" + absolute + "\"\n"), std::string::npos) << text;
}

// A model file too: the config file then draws it from any directory.
TEST(PrintConfig, WritesARelativeModelPathAsAnAbsoluteOne) {
  const std::string text = printed({}, {"--model", "./sub/../gem.obj"});
  const std::string absolute = (std::filesystem::current_path() / "gem.obj").string();
  EXPECT_NE(text.find("\nmodel = \"" + absolute + "\"\n"), std::string::npos) << text;
}

// A ramp file named by its bare name (it is no ramp of the library) is written by its path, so
// that the config file reads it from any directory; a name of the library stays a name, as it
// wins over a file of that name.
TEST(PrintConfig, WritesARampFileNamedByItsBareNameByItsPath) {
  const testing::TempDir directory;
  directory.write("mine", "glyphs = .:oO@\n");
  directory.write("classic", "glyphs = .#\n");
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(directory.path());
  const std::string text = printed({}, {"--ramp", "mine"});
  const std::string named = printed({}, {"--ramp", "classic"});
  std::filesystem::current_path(previous);
  const std::string path = (std::filesystem::canonical(directory.path()) / "mine").string();
  EXPECT_NE(text.find("\nramp = \"" + path + "\"\n"), std::string::npos) << text;
  EXPECT_NE(named.find("\nramp = \"classic\"\n"), std::string::npos) << named;
  const ConfigHome config(text);
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {})).ramp, path);
}

TEST(PrintConfig, RefusesAValueAConfigFileCannotHold) {
  // A TOML file holds UTF-8 text only; a path may be any bytes.
  const auto early = std::get<EarlyExit>(parse({"--ramp", "/tmp/a\xFF.ramp", "--print-config"}));
  EXPECT_EQ(early.code, kExitUsage);
  EXPECT_EQ(early.err,
            "donut-tui: --ramp '/tmp/a\\xff.ramp' cannot be written in a config file: it is not "
            "UTF-8, and a TOML file holds only UTF-8 text\n");
}

TEST(OptionTable, ItsDefaultsAreWhatTheProgramDoesWithoutTheOption) {
  for (const OptionRow& row : option_table()) {
    if (row.default_value.empty() || row.read == nullptr || row.kind == ValueKind::Flag) {
      continue;
    }
    std::vector<std::string> args = {row.long_name(), row.default_value};
    std::vector<std::string> without;
    // An option that only goes with --dump or --benchmark is compared there.
    if ((row.runs & kRunInteractive) == 0) {
      args.insert(args.begin(), "--dump");
      without.emplace_back("--dump");
    }
    EXPECT_EQ(fingerprint(parse_ok(args)), fingerprint(parse_ok(without)))
        << row.long_name() << " " << row.default_value;
  }
}

TEST(OptionTable, HelpShowsEachOptionsRangeAndDefault) {
  const std::string help = std::get<EarlyExit>(parse({"--help"})).out;
  EXPECT_NE(help.find("--radius R             major radius (the tube's is 1), 1 to 10 [2]\n"),
            std::string::npos)
      << help;
  for (const OptionRow& row : option_table()) {
    EXPECT_NE(help.find(row.help()), std::string::npos) << row.long_name();
    EXPECT_NE(help.find(row.long_name()), std::string::npos) << row.long_name();
  }
}

TEST(OptionTable, TheExampleConfigFileIsValid) {
  OptionEnvironment environment;
  const auto parsed = parse_in(
      environment, {"--config", std::string(DONUT_SOURCE_DIR) + "/doc/config.example.toml"});
  ASSERT_TRUE(std::holds_alternative<Options>(parsed)) << std::get<EarlyExit>(parsed).err;
  EXPECT_NE(fingerprint(std::get<Options>(parsed)), fingerprint(parse_ok({})));
}

// The default colour is for a start that chose none: a look brings its own, or none (classic).
TEST(Options, ALookKeepsItsOwnColour) {
  EXPECT_TRUE(parse_ok({}).colour_by_default);
  EXPECT_FALSE(parse_ok({"--look", "glacier"}).colour_by_default);
  EXPECT_FALSE(parse_ok({"--look", "classic"}).colour_by_default);
  EXPECT_FALSE(parse_ok({"--colour", "ice"}).colour_by_default);
}

// A palette of one's own from the config file: its anchors joined as the built-in ones are, in
// use as "mine", written back by --print-config; NO_COLOR and --dump drop it as they drop
// colour = "..." from the file.
TEST(ConfigFile, APaletteOfOnesOwnIsMadeFromItsAnchors) {
  const ConfigHome config("palette = [\"#201000\", \"#ff8000\", \"#FFFFE0\"]\n");
  const Options options = std::get<Options>(parse_in(config.environment, {}));
  const ColourPalette& custom = colour_palettes().at(options.start.palette);
  EXPECT_EQ(custom.name, kCustomPalette);
  EXPECT_EQ(custom.anchors, (std::vector<int>{0x201000, 0xFF8000, 0xFFFFE0}));
  EXPECT_EQ(custom.colours24.front(), 0x201000);
  EXPECT_EQ(custom.colours24.back(), 0xFFFFE0);
  EXPECT_EQ(custom.colours24, custom_palette("again", custom.anchors).colours24);
  EXPECT_FALSE(options.colour_by_default);
  const Options printed = std::get<Options>(parse_in(config.environment, {"--print-config"}));
  ASSERT_TRUE(printed.printed_config);
  EXPECT_NE(printed.printed_config->find("palette = [\"#201000\", \"#ff8000\", \"#FFFFE0\"]"),
            std::string::npos)
      << *printed.printed_config;
  OptionEnvironment no_color = config.environment;
  no_color.no_color = true;
  EXPECT_EQ(std::get<Options>(parse_in(no_color, {})).start.palette, kPaletteOff);
  EXPECT_EQ(std::get<Options>(parse_in(config.environment, {"--dump"})).start.palette, kPaletteOff);
  const Options line = std::get<Options>(parse_in({}, {"--palette", "#000000,#ffffff"}));
  EXPECT_EQ(colour_palettes().at(line.start.palette).anchors,
            (std::vector<int>{0x000000, 0xFFFFFF}));
}

INSTANTIATE_TEST_SUITE_P(
    Palettes, BadConfigFiles,
    ::testing::Values(
        BadConfig{"palette = [\"#201000\"]\n",
                  "line 1: palette takes 2 to 16 colours, dimmest first, like [\"#201000\", "
                  "\"#ff8000\", \"#ffffe0\"]; got 1"},
        BadConfig{"radius = 3\npalette = []\n",
                  "line 2: palette takes 2 to 16 colours, dimmest first, like [\"#201000\", "
                  "\"#ff8000\", \"#ffffe0\"]; got 0"},
        BadConfig{"palette = \"#201000\"\n",
                  "line 1: palette takes 2 to 16 colours, dimmest first, like [\"#201000\", "
                  "\"#ff8000\", \"#ffffe0\"]; got 1"},
        BadConfig{"palette = [\"#20100\", \"#ffffff\"]\n",
                  "line 1: palette '#20100' is not a colour; write each as #RRGGBB, like "
                  "\"#ff8000\""},
        BadConfig{"palette = [\"red\", \"#ffffff\"]\n",
                  "line 1: palette 'red' is not a colour; write each as #RRGGBB, like "
                  "\"#ff8000\""},
        BadConfig{"palette = [\"#201000\", \"#ff80zz\"]\n",
                  "line 1: palette '#ff80zz' is not a colour; write each as #RRGGBB, like "
                  "\"#ff8000\""},
        BadConfig{"palette = [\"#ffffe0\", \"#201000\"]\n",
                  "line 1: palette '#201000' is not lighter than '#ffffe0'; give the colours "
                  "dimmest first"},
        BadConfig{"palette = [1, 2]\n",
                  "line 1: palette expects texts in quotes in its array, like [\"#201000\", "
                  "\"#ffffe0\"], got the number 1"},
        BadConfig{"palette = [\"#201000,#ffffe0\"]\n",
                  "line 1: palette expects texts in quotes in its array, like [\"#201000\", "
                  "\"#ffffe0\"], got the string '#201000,#ffffe0'"},
        BadConfig{"palette = 3\n", "line 1: palette expects a text in quotes, got the number 3"}));

}  // namespace
}  // namespace donut

namespace donut {
namespace {

std::string refusal(const std::vector<std::string>& args) {
  const auto result = parse(args);
  return std::holds_alternative<EarlyExit>(result) ? std::get<EarlyExit>(result).err : "";
}

TEST(Options, ShapeTakesATableRowAndItsParameters) {
  const Options sphere = parse_ok({"--shape", "sphere"});
  EXPECT_EQ(surface_table()[sphere.start.shape].name, "sphere");
  const Options quadric = parse_ok({"--shape", "superquadric:e1=0.5,e2=1.5"});
  const std::size_t row = *find_surface("superquadric");
  EXPECT_EQ(quadric.start.shape, row);
  EXPECT_EQ(quadric.start.shape_values[row][0], 0.5);
  EXPECT_EQ(quadric.start.shape_values[row][1], 1.5);
  const Options torus = parse_ok({"--shape", "torus:R=3,r=0.5"});
  EXPECT_EQ(torus.start.major_radius, 3.0);
  EXPECT_EQ(torus.start.shape_values[0][1], 0.5);
  EXPECT_NE(refusal({"--shape", "cube"}).find("use one of torus, sphere"), std::string::npos);
  EXPECT_NE(refusal({"--shape", "sphere:r=2"}).find("takes no parameters"), std::string::npos);
  EXPECT_NE(refusal({"--shape", "superquadric:e1=9"}).find("out of range"), std::string::npos);
}

}  // namespace
}  // namespace donut
