// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/math/vec3.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/projection.hpp"

namespace donut {

inline constexpr double kMinCellAspect = 0.25;
inline constexpr double kMaxCellAspect = 4.0;
inline constexpr int kMaxFrameSide = 1000;     // --size, either way
inline constexpr int kMaxFrames = 10'000'000;  // --frames
inline constexpr int kMaxBenchmarkFrames = 1'000'000;
inline constexpr RasterGeometry kDefaultDumpSize{80, 24, 2.0};
inline constexpr std::string_view kDefaultPalette = "fire";

// What a command line does: the interactive run, or the run its mode option asks for.
enum Run : unsigned {
  kRunInteractive = 1U << 0U,
  kRunDump = 1U << 1U,
  kRunBenchmark = 1U << 2U,
  kRunListRamps = 1U << 3U,
  kRunHelp = 1U << 4U,
  kRunVersion = 1U << 5U,
  kRunPrintConfig = 1U << 6U,
};
// In this order when messages list them.
inline constexpr std::array<Run, 7> kRuns = {kRunInteractive, kRunDump, kRunBenchmark,
                                             kRunListRamps,   kRunHelp, kRunVersion,
                                             kRunPrintConfig};
inline constexpr unsigned kDrawingRuns = kRunInteractive | kRunDump | kRunBenchmark;

// What the command line (and the config file) ask for, validated.
struct Options {
  Run run = kRunInteractive;  // the run the command line chose (help and version exit early)
  DonutState start;
  std::string ramp{kBuiltInRampName};  // a name from the library or a file path
  std::string ramp_origin = "--ramp";  // where `ramp` came from, for messages about it
  std::string mode_origin = "--mode";  // and the mode
  std::optional<std::size_t> look;     // --look's, an index into looks() (ui/looks.hpp)
  int fps = kDefaultFps;
  double cell_aspect = 2.0;
  bool status_line = true;
  bool mouse = true;         // --no-mouse turns it off
  bool screensaver = false;  // -s, --screensaver
  std::optional<int> tour;  // --tour: seconds a stop; empty: kDefaultTourSeconds with -s, else none
  int frames = 1;
  std::optional<int> benchmark_frames;
  int width = kDefaultDumpSize.width;  // --size, for --dump and --benchmark
  int height = kDefaultDumpSize.height;
  ColourDepth dump_depth = ColourDepth::Indexed;  // --dump --colour: 24-bit where COLORTERM says
  // No --colour anywhere and NO_COLOR unset: the interactive run colours the picture in
  // kDefaultPalette where the terminal has 256 colours or more (--dump stays plain).
  bool colour_by_default = false;
  std::string frame_log;      // --frame-log: when each frame was drawn, for pacing measurements
  std::string record;         // --record: an asciicast v2 recording of what the terminal was sent
  std::string model;          // --model: a mesh file, one more shape (the runs that draw read it)
  bool shape_pinned = false;  // --shape or --model given: the tour keeps the start's shape
  // --print-config: the settings as a config file, to print once the ramp is found.
  std::optional<std::string> printed_config;
};

// Help, version or a bad command line: print this and exit.
struct EarlyExit {
  int code = 0;
  std::string out;
  std::string err;
};

// What the options read from the environment. Empty by default: no config file, NO_COLOR unset.
struct OptionEnvironment {
  std::string xdg_config_home;  // XDG_CONFIG_HOME ("" when unset)
  std::string home;             // HOME
  bool no_color = false;        // NO_COLOR set and not empty
  bool direct_colour = false;   // COLORTERM announces 24-bit colour

  static OptionEnvironment of_this_process();
};

// The command line `args` (the program's name first), after the config file that `environment`
// points to (or --config names).
std::variant<Options, EarlyExit> parse_command_line(const std::vector<std::string>& args,
                                                    const OptionEnvironment& environment = {});
std::string_view version();

// Value parsers; they throw InputError naming `option`.
double parse_number(std::string_view text, const std::string& option);
int parse_integer(std::string_view text, const std::string& option);
std::vector<double> parse_numbers(std::string_view text, std::size_t count,
                                  const std::string& option);
std::pair<int, int> parse_dimensions(std::string_view text, const std::string& option,
                                     std::string_view example);

}  // namespace donut
