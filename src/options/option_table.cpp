// SPDX-License-Identifier: MIT
#include "donut/options/option_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <utility>

#include "donut/colour/palette.hpp"
#include "donut/options/option_details.hpp"
#include "donut/options/option_factories.hpp"
#include "donut/options/option_readers.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/scene/sampling.hpp"
#include "donut/scene/tour.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/ui/looks.hpp"

namespace donut {
namespace {

using namespace option_rows;  // the table's own building blocks

// The ambient fill a light brings (light_ambient()), for --ambient's help.
std::string lights_ambient() {
  return "0 from the front, more as the light turns away, up to " + number_text(kMostAmbient) +
         " from behind";
}

constexpr unsigned kSettingRuns = kDrawingRuns | kRunPrintConfig;

// The rows that choose the run and say where the settings are.
void add_run_rows(std::vector<OptionRow>& rows) {
  rows.push_back(
      selecting(kRunHelp, {.names = "-h,--help", .summary = "print this help and exit"}));
  rows.push_back(
      selecting(kRunVersion, {.names = "--version", .summary = "print the version and exit"}));
  rows.push_back(file_name_into(nullptr, {.names = "--config",
                                          .summary = "read the settings from FILE",
                                          .unset = "~/.config/donut-tui/config.toml",
                                          .runs = kDrawingRuns | kRunListRamps | kRunPrintConfig}));
  rows.push_back(selecting(
      kRunPrintConfig,
      {.names = "--print-config", .summary = "print the settings as a config file and exit"}));
}

// The rows of the donut's motion.
void add_motion_rows(std::vector<OptionRow>& rows) {
  const auto as_is = [](AngularRates rates) { return rates; };
  rows.push_back(triple_into(&DonutState::rates, Bounds{-kMaxRate, kMaxRate}, as_is,
                             {.names = "--rates",
                              .value_name = "A,B,G",
                              .summary = "rad/s about x,y,z",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(triple_into(&DonutState::angles, std::nullopt,
                             [](EulerAngles angles) { return wrapped(angles); },
                             {.names = "--angles",
                              .value_name = "A,B,G",
                              .summary = "start angles about x,y,z in radians",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(number_into(&DonutState::speed, {kMinSpeed, kMaxSpeed},
                             {.names = "--speed",
                              .value_name = "N",
                              .summary = "speed of every rate, as the digit keys",
                              .runs = kSettingRuns,
                              .config_key = true}));
}

// The rows of the donut's shape, and of the ramp.
void add_shape_rows(std::vector<OptionRow>& rows) {
  rows.push_back(number_into(&DonutState::major_radius, {kMinMajorRadius, kMaxMajorRadius},
                             {.names = "--radius",
                              .value_name = "R",
                              .summary = "major radius (the tube's is 1)",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back({.names = "--shape",
                  .value_name = "NAME[:K=V,...]",
                  .kind = ValueKind::Text,
                  .summary = "the surface drawn, with any of its parameters",
                  .details = shape_details(),
                  .default_value = std::string(surface_table()[0].name),
                  .runs = kSettingRuns,
                  .config_key = true,
                  .choices = names_of(surface_table(), &SurfaceSpec::name),
                  .read = read_shape});
  rows.push_back(number_into(&DonutState::density, {kMinDensity, kMaxDensity},
                             {.names = "--density",
                              .value_name = "D",
                              .summary = "sampling density times automatic",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back({.names = "--samples",
                  .value_name = "TxP",
                  .kind = ValueKind::Text,
                  .summary = "exact samples around the ring x the tube",
                  .bounds = Bounds{4, kMaxSamplesPerCircle},
                  .range_note = ", at most " + std::to_string(kMaxSamples) + " in all",
                  .unset = "automatic",
                  .runs = kSettingRuns,
                  .config_key = true,
                  .read = read_samples});
  rows.push_back(
      file_name_into(&Options::model, {.names = "--model",
                                       .summary = "draw a mesh from a file, one more shape",
                                       .unset = "the shapes alone",
                                       .runs = kSettingRuns,
                                       .config_key = true}));
  rows.push_back({.names = "--ramp",
                  .value_name = "NAME|PATH",
                  .kind = ValueKind::Text,
                  .summary = "a ramp from --list-ramps, or a ramp file",
                  .default_value = Options{}.ramp,
                  .runs = kSettingRuns | kRunListRamps,
                  .config_key = true,
                  .completion = Completion::Ramps,
                  .read = read_ramp});
  rows.push_back(
      selecting(kRunListRamps, {.names = "--list-ramps", .summary = "list the ramps and exit"}));
  rows.push_back(number_into(&Options::fps, {kMinFps, kMaxFps},
                             {.names = "--fps",
                              .value_name = "N",
                              .summary = "frames per second",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(number_into(&Options::cell_aspect, {kMinCellAspect, kMaxCellAspect},
                             {.names = "--cell-aspect",
                              .value_name = "RATIO",
                              .summary = "cell height / width",
                              .runs = kSettingRuns,
                              .config_key = true}));
}

// The rows of the light and of how the picture is drawn.
void add_look_rows(std::vector<OptionRow>& rows) {
  const Vec3d light = Options{}.start.toward_light;
  rows.push_back({.names = "--look",
                  .value_name = "NAME",
                  .kind = ValueKind::Text,
                  .summary = "a named look: mode, colour, light and ramp",
                  .unset = "each of those as its own option says",
                  .runs = kSettingRuns,
                  .config_key = true,
                  .completion = Completion::Choices,
                  .choices = names_of(looks(), &Look::name),
                  .read = read_look});
  rows.push_back({.names = "--light",
                  .value_name = "X,Y,Z|NAME",
                  .kind = ValueKind::Numbers,
                  .summary = "towards the light",
                  .form = "X,Y,Z (x right, y up, z away; not 0,0,0)",
                  .default_value = number_text(light.x) + "," + number_text(light.y) + "," +
                                   number_text(light.z),
                  .runs = kSettingRuns,
                  .config_key = true,
                  .completion = Completion::Choices,
                  .choices = names_of(light_presets(), &LightPreset::name),
                  .read = read_light});
  rows.push_back(number_into(&DonutState::ambient, {0.0, 1.0},
                             {.names = "--ambient",
                              .value_name = "A",
                              .summary = "fill light from the viewer's side",
                              .unset = lights_ambient(),
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(number_into(&DonutState::specular, {0.0, 1.0},
                             {.names = "--specular",
                              .value_name = "S",
                              .summary = "strength of the highlight",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(on_off_into(&DonutState::shadows, {.names = "--shadows",
                                                    .value_name = "on|off",
                                                    .summary = "the donut shades itself",
                                                    .unset = "on in colour, off in monochrome",
                                                    .runs = kSettingRuns,
                                                    .config_key = true}));
  rows.push_back(choice_into(&DonutState::projection,
                             names_of(kProjectionNames, &ProjectionName::name),
                             {.names = "--projection",
                              .value_name = "KIND",
                              .summary = "how the donut is projected",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(choice_into(&DonutState::mode, names_of(render_modes(), &ModeSpec::name),
                             {.names = "--mode",
                              .value_name = "MODE",
                              .summary = "how finely each cell is drawn",
                              .runs = kSettingRuns,
                              .config_key = true},
                             nullptr, &Options::mode_origin));
  rows.push_back(choice_into(&DonutState::palette,
                             names_of(colour_palettes(), &ColourPalette::name),
                             {.names = "--colour",
                              .alias = "--color",
                              .value_name = "NAME",
                              .summary = "colour by brightness",
                              .unset = std::string(kDefaultPalette) +
                                       " where the terminal has 256 colours and NO_COLOR is "
                                       "unset, else off",
                              .runs = kSettingRuns,
                              .config_key = true},
                             find_palette));
  rows.push_back({.names = "--palette",
                  .value_name = "#RGB,...",
                  .kind = ValueKind::Texts,
                  .summary = "colour by a palette of your own",
                  .form = "#RRGGBB colours, each lighter than the one before",
                  .unset = "the --colour palette",
                  .runs = kSettingRuns,
                  .config_key = true,
                  .read = read_palette});
}

// The rows of the interactive run's manners.
void add_manner_rows(std::vector<OptionRow>& rows) {
  rows.push_back(flag_off_into(&Options::status_line, {.names = "--no-hud",
                                                       .summary = "start without the status line",
                                                       .runs = kSettingRuns,
                                                       .config_key = true}));
  rows.push_back(flag_into(
      &DonutState::paused,
      {.names = "--paused", .summary = "start paused", .runs = kSettingRuns, .config_key = true}));
  rows.push_back(flag_off_into(&Options::mouse, {.names = "--no-mouse",
                                                 .summary = "leave the mouse to the terminal",
                                                 .runs = kRunInteractive | kRunPrintConfig,
                                                 .config_key = true}));
  rows.push_back(
      flag_into(&Options::screensaver, {.names = "-s,--screensaver",
                                        .summary = "a screensaver: any key or click quits",
                                        .runs = kRunInteractive}));
  rows.push_back(number_into(&Options::tour, {kMinTourSeconds, kMaxTourSeconds},
                             {.names = "--tour",
                              .value_name = "SECONDS",
                              .summary = "a new shape and look every SECONDS",
                              .unset = std::to_string(kDefaultTourSeconds) + " with -s, else none",
                              .runs = kRunInteractive}));
}

// The rows of the runs without a terminal, and of the files a run writes.
void add_output_rows(std::vector<OptionRow>& rows) {
  rows.push_back(selecting(
      kRunDump, {.names = "--dump", .summary = "print a frame as text instead of running"}));
  rows.push_back(number_into(&Options::frames, {1, kMaxFrames},
                             {.names = "--frames",
                              .value_name = "N",
                              .summary = "with --dump: print the Nth frame",
                              .runs = kRunDump}));
  rows.push_back(
      {.names = "--size",
       .value_name = "WxH",
       .kind = ValueKind::Text,
       .summary = "with --dump or --benchmark: the frame size",
       .bounds = Bounds{kMinFrameWidth, kMaxFrameSide},
       .second_bounds = Bounds{kMinFrameHeight, kMaxFrameSide},
       .default_value = std::to_string(Options{}.width) + "x" + std::to_string(Options{}.height),
       .runs = kRunDump | kRunBenchmark,
       .runs_note = " (a terminal has its own size)",
       .read = read_size});
  rows.push_back(number_into(
      &Options::benchmark_frames, {1, kMaxBenchmarkFrames},
      selecting(kRunBenchmark,
                {.names = "--benchmark", .value_name = "N", .summary = "time N frames headless"})));
  rows.push_back(
      file_name_into(&Options::frame_log, {.names = "--frame-log",
                                           .summary = "write when each frame was drawn, in seconds",
                                           .runs = kRunInteractive}));
  rows.push_back(file_name_into(
      &Options::record,
      {.names = "--record", .summary = "record the run as an asciicast", .runs = kRunInteractive}));
}

std::vector<OptionRow> build_table() {
  std::vector<OptionRow> rows;
  add_run_rows(rows);
  add_motion_rows(rows);
  add_shape_rows(rows);
  add_look_rows(rows);
  add_manner_rows(rows);
  add_output_rows(rows);
  // The man page's sentences, from their own table (--shape's is made from the surface table).
  for (OptionRow& row : rows) {
    if (row.details.empty()) {
      row.details = option_details(row.long_name());
    }
  }
  return rows;
}

}  // namespace

// Whole numbers in full (10000000, not 1e+07), others as short as they go and read back the same.
std::string number_text(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return {buffer.data(), result.ptr};
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& known) {
  // Edits (insert, delete, replace, swap two neighbours) between two short strings.
  const auto distance = [](std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) {
      for (std::size_t j = 0; j <= b.size(); ++j) {
        if (i == 0 || j == 0) {
          d[i][j] = i + j;
          continue;
        }
        d[i][j] = std::min(
            {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
      }
    }
    return d[a.size()][b.size()];
  };
  // Suggest only close matches: one edit in a short name (foo is not fps), two in a longer one;
  // the dashes of an option do not count.
  const auto bare = [](std::string_view text) {
    return text.substr(std::min(text.find_first_not_of('-'), text.size()));
  };
  std::string nearest;
  std::size_t best = std::clamp<std::size_t>(bare(name).size() / 3, 1, 2) + 1;
  for (const std::string& candidate : known) {
    const std::size_t edits = distance(bare(name), bare(candidate));
    if (edits < best) {
      best = edits;
      nearest = candidate;
    }
  }
  return nearest;
}

std::string OptionRow::long_name() const {
  const auto comma = names.rfind(',');
  return std::string(comma == std::string_view::npos ? names : names.substr(comma + 1));
}

std::vector<std::string> OptionRow::spellings() const {
  std::vector<std::string> all;
  std::string_view rest = names;
  for (auto comma = rest.find(','); comma != std::string_view::npos; comma = rest.find(',')) {
    all.emplace_back(rest.substr(0, comma));
    rest.remove_prefix(comma + 1);
  }
  all.emplace_back(rest);
  if (!alias.empty()) {
    all.emplace_back(alias);
  }
  return all;
}

std::string OptionRow::key() const {
  return long_name().substr(2);
}

std::string OptionRow::range() const {
  std::string text = form;
  if (bounds && second_bounds) {
    text += number_text(bounds->low) + "x" + number_text(second_bounds->low) + " to " +
            number_text(bounds->high) + "x" + number_text(second_bounds->high);
  } else if (bounds) {
    text += (kind == ValueKind::Number ? "" : "each ") + range_text(*bounds);
  }
  text += range_note;
  if (!choices.empty()) {
    text += (text.empty() ? "" : ", or ") + either(choices);
  }
  return text;
}

std::string OptionRow::help() const {
  std::string text = summary;
  if (const std::string values = range(); !values.empty()) {
    text += (choices.empty() ? ", " : ": ") + values;
  }
  if (!default_value.empty() || !unset.empty()) {
    text += " [" + (default_value.empty() ? unset : default_value) + "]";
  }
  return text;
}

double OptionRow::number(const std::string& text, const std::string& label) const {
  const double value = parse_number(text, label);
  if (bounds) {
    require_range(value, *bounds, label, text);
  }
  return value;
}

int OptionRow::integer(const std::string& text, const std::string& label) const {
  const int value = parse_integer(text, label);
  if (bounds) {
    require_range(value, *bounds, label, text);
  }
  return value;
}

std::vector<double> OptionRow::numbers(const std::string& text, std::size_t count,
                                       const std::string& label) const {
  auto values = parse_numbers(text, count, label);
  for (const double value : values) {
    if (bounds) {
      require_range(value, *bounds, label, text);
    }
  }
  return values;
}

const std::vector<OptionRow>& option_table() {
  static const std::vector<OptionRow> table = build_table();
  return table;
}

const OptionRow* find_option(std::string_view name) {
  for (const OptionRow& row : option_table()) {
    const auto spellings = row.spellings();
    if (std::find(spellings.begin(), spellings.end(), name) != spellings.end()) {
      return &row;
    }
  }
  return nullptr;
}

const OptionRow* find_config_key(std::string_view key) {
  const OptionRow* row = find_option("--" + std::string(key));
  return row != nullptr && row->config_key ? row : nullptr;
}

std::string run_names(unsigned runs) {
  std::vector<std::string> names;
  for (const Run run : kRuns) {
    if ((runs & run) == 0) {
      continue;
    }
    if (run == kRunInteractive) {
      names.emplace_back("the interactive run");
      continue;
    }
    for (const OptionRow& row : option_table()) {
      if (row.selects == run) {
        names.push_back(row.long_name());
      }
    }
  }
  return either(names).empty() ? "?" : either(names);
}

}  // namespace donut
