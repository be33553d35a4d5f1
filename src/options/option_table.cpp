// SPDX-License-Identifier: MIT
#include "donut/options/option_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <utility>

#include "donut/colour/palette.hpp"
#include "donut/options/option_factories.hpp"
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

void read_light(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options) {
  DonutState& start = options.start;
  if (text.find(',') == std::string::npos) {
    const std::size_t preset = index_of(row.choices, text);
    if (preset >= row.choices.size()) {
      throw InputError(label + " " + in_quotes(text) + " is unknown; use X,Y,Z or one of " +
                       comma_list(row.choices));
    }
    start.toward_light = light_presets().at(preset).toward;
    start.light = static_cast<int>(preset);
    return;
  }
  const auto light = row.numbers(text, 3, label);
  // Scaled by the largest component first, so that neither 1e300 nor 1e-300 overflows.
  const double largest = std::max({std::abs(light[0]), std::abs(light[1]), std::abs(light[2])});
  if (largest == 0.0) {
    throw InputError(label + " " + text + " has no direction; give a non-zero X,Y,Z");
  }
  const Vec3d direction{light[0] / largest, light[1] / largest, light[2] / largest};
  start.toward_light = (1.0 / length(direction)) * direction;
  // A preset's direction is that preset, so that `l` goes on from it.
  start.light = find_light_preset(start.toward_light);
}

// A look's fields, read before the options that set them one by one (which follow it in the
// table), so that those override it; its ramp by name, found with the others later.
void read_look(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options) {
  const std::size_t index = read_choice(row, text, label, index_of(row.choices, text));
  const Look& look = looks()[index];
  wear_look(look, RampLibrary{}, options.start);
  options.ramp = std::string(look.ramp);
  options.ramp_origin = label + " " + text;
  options.look = index;
}

void read_samples(const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
  const auto [theta, phi] = parse_dimensions(text, label, "400x136");
  require_range(theta, *row.bounds, label, text);
  require_range(phi, *row.bounds, label, text);
  const SampleCounts counts{theta, phi};
  if (counts.total() > kMaxSamples) {
    throw InputError(label + " " + text + " is " + std::to_string(counts.total()) +
                     " samples; use at most " + std::to_string(kMaxSamples));
  }
  options.start.samples = counts;
}

void read_size(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options) {
  const auto [width, height] = parse_dimensions(text, label, "80x24");
  const auto outside = [](int value, const Bounds& bounds) {
    return value < bounds.low || value > bounds.high;
  };
  if (outside(width, *row.bounds) || outside(height, *row.second_bounds)) {
    throw InputError(label + " " + text + " is out of range; use " + row.range());
  }
  options.width = width;
  options.height = height;
}

void read_ramp(const OptionRow&, const std::string& text, const std::string& label,
               Options& options) {
  options.ramp = text;
  options.ramp_origin = label;
}

// The most anchors a palette of one's own takes.
constexpr std::size_t kMostAnchors = 16;

// "#RRGGBB" as 0xRRGGBB, or -1.
int colour_of(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') {
    return -1;
  }
  int rgb = 0;
  for (const char digit : text.substr(1)) {
    const auto lower = static_cast<char>(digit | 0x20);
    const int value = digit >= '0' && digit <= '9'   ? digit - '0'
                      : lower >= 'a' && lower <= 'f' ? lower - 'a' + 10
                                                     : -1;
    if (value < 0) {
      return -1;
    }
    rgb = rgb << 4 | value;
  }
  return rgb;
}

// --palette: #RRGGBB anchors, dimmest first, made into the palette "mine" and put in use.
void read_palette(const OptionRow&, const std::string& text, const std::string& label,
                  Options& options) {
  std::vector<int> anchors;
  std::string_view rest = text;
  std::string_view previous;
  while (!text.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const int rgb = colour_of(item);
    if (rgb < 0) {
      throw InputError(label + " " + in_quotes(std::string(item)) +
                       " is not a colour; write each as #RRGGBB, like \"#ff8000\"");
    }
    if (!anchors.empty() && oklab_of(rgb).lightness <= oklab_of(anchors.back()).lightness) {
      throw InputError(label + " " + in_quotes(std::string(item)) + " is not lighter than " +
                       in_quotes(std::string(previous)) + "; give the colours dimmest first");
    }
    anchors.push_back(rgb);
    previous = item;
    if (comma == std::string_view::npos) {
      break;
    }
    rest.remove_prefix(comma + 1);
  }
  if (anchors.size() < 2 || anchors.size() > kMostAnchors) {
    throw InputError(label + " takes 2 to " + std::to_string(kMostAnchors) +
                     " colours, dimmest first, like [\"#201000\", \"#ff8000\", \"#ffffe0\"]; got " +
                     std::to_string(anchors.size()));
  }
  options.start.palette = use_custom_palette(std::move(anchors));
}

constexpr unsigned kSettingRuns = kDrawingRuns | kRunPrintConfig;

// The rows that choose the run and say where the settings are.
void add_run_rows(std::vector<OptionRow>& rows) {
  rows.push_back(selecting(kRunHelp, {.names = "-h,--help",
                                      .summary = "print this help and exit",
                                      .details = "print the options and the keys, and exit"}));
  rows.push_back(
      selecting(kRunVersion, {.names = "--version", .summary = "print the version and exit"}));
  rows.push_back(file_name_into(
      nullptr, {.names = "--config",
                .summary = "read the settings from FILE",
                .details = "read the settings from FILE instead of the usual config file; FILE "
                           "must exist",
                .unset = "~/.config/donut-tui/config.toml",
                .runs = kDrawingRuns | kRunListRamps | kRunPrintConfig}));
  rows.push_back(selecting(
      kRunPrintConfig,
      {.names = "--print-config",
       .summary = "print the settings as a config file and exit",
       .details = "print the settings (the config file's, then the command line's) as a config "
                  "file, and exit"}));
}

// The rows of the donut's shape and motion, and of the ramp.
// --shape NAME[:KEY=VALUE,...]: a row of the surface table and any of its parameters.
void read_shape(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options) {
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const auto shape = find_surface(name);
  if (!shape) {
    throw InputError(label + " " + in_quotes(name) + " is unknown; use one of " + surface_names());
  }
  const SurfaceSpec& spec = surface_table()[*shape];
  DonutState& start = options.start;
  start.shape = *shape;
  std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string pair = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const std::size_t equals = pair.find('=');
    const std::string key = pair.substr(0, equals);
    std::size_t k = 0;
    while (k < spec.parameter_count && spec.parameters[k].key != key) {
      ++k;
    }
    if (equals == std::string::npos || k == spec.parameter_count) {
      std::string keys;
      for (std::size_t i = 0; i < spec.parameter_count; ++i) {
        keys += (keys.empty() ? "" : ", ") + std::string(spec.parameters[i].key);
      }
      std::string message = label + " " + in_quotes(pair) + ": " + std::string(spec.name);
      if (keys.empty()) {
        message += " takes no parameters";
      } else {
        message += " takes KEY=VALUE with KEY one of ";
        message += keys;
      }
      throw InputError(message);
    }
    const SurfaceParameter& parameter = spec.parameters[k];
    const OptionRow bounded{.bounds = Bounds{parameter.low, parameter.high}};
    std::string what = label;
    what += ' ';
    what += key;
    const double value = bounded.number(pair.substr(equals + 1), what);
    if (spec.kind == SurfaceKind::Torus && k == 0) {
      start.major_radius = value;  // the torus's R is --radius's
    } else {
      start.shape_values[*shape][k] = value;
    }
  }
  (void)row;
}

// The man page's sentence for --shape: every surface and its parameters, from the table.
std::string shape_details() {
  std::string text = "the surface drawn, and any of its parameters: ";
  for (const SurfaceSpec& spec : surface_table()) {
    text += std::string(spec.name) + " (" + std::string(spec.description);
    for (std::size_t k = 0; k < spec.parameter_count; ++k) {
      const SurfaceParameter& p = spec.parameters[k];
      text += "; " + std::string(p.key) + ", " + std::string(p.description) + ", " +
              number_text(p.low) + " to " + number_text(p.high) + ", default " +
              number_text(p.default_value);
    }
    text += "), ";
  }
  text.resize(text.size() - 2);
  return text + "; n and N step through them, - and + change the first parameter";
}

void add_shape_rows(std::vector<OptionRow>& rows) {
  const auto as_is = [](AngularRates rates) { return rates; };
  rows.push_back(triple_into(&DonutState::rates, Bounds{-kMaxRate, kMaxRate}, as_is,
                             {.names = "--rates",
                              .value_name = "A,B,G",
                              .summary = "rad/s about x,y,z",
                              .details = "rotation rates about x, y and z in rad/s",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(triple_into(
      &DonutState::angles, std::nullopt, [](EulerAngles angles) { return wrapped(angles); },
      {.names = "--angles",
       .value_name = "A,B,G",
       .summary = "start angles about x,y,z in radians",
       .details = "start angles about x, y and z in radians (0,0,0 is face-on)",
       .runs = kSettingRuns,
       .config_key = true}));
  rows.push_back(number_into(&DonutState::speed, {kMinSpeed, kMaxSpeed},
                             {.names = "--speed",
                              .value_name = "N",
                              .summary = "speed of every rate, as the digit keys",
                              .details = "the speed of every rate, as the digit keys set it: 1 a "
                                         "quarter, 3 half, 5 as the rates say, 7 twice and 9 "
                                         "four times as fast",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(number_into(&DonutState::major_radius, {kMinMajorRadius, kMaxMajorRadius},
                             {.names = "--radius",
                              .value_name = "R",
                              .summary = "major radius (the tube's is 1)",
                              .details = "the major radius; the tube radius is 1",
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
                  .choices =
                      [] {
                        std::vector<std::string> names;
                        for (const SurfaceSpec& spec : surface_table()) {
                          names.emplace_back(spec.name);
                        }
                        return names;
                      }(),
                  .read = read_shape});
  rows.push_back(number_into(&DonutState::density, {kMinDensity, kMaxDensity},
                             {.names = "--density",
                              .value_name = "D",
                              .summary = "sampling density times automatic",
                              .details = "linear sampling density, times the automatic one",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back({.names = "--samples",
                  .value_name = "TxP",
                  .kind = ValueKind::Text,
                  .summary = "exact samples around the ring x the tube",
                  .details = "exact sample counts: T around the ring (theta), P around the tube "
                             "(phi); not with --density",
                  .bounds = Bounds{4, kMaxSamplesPerCircle},
                  .range_note = ", at most " + std::to_string(kMaxSamples) + " in all",
                  .unset = "automatic",
                  .runs = kSettingRuns,
                  .config_key = true,
                  .read = read_samples});
  rows.push_back(file_name_into(
      &Options::model,
      {.names = "--model",
       .summary = "draw a mesh from a file instead of the torus",
       .details = "draw the triangle mesh in FILE (OBJ, STL, PLY, glTF and the other formats of "
                  "Open Asset Import Library) instead of the torus, fitted to the screen as the "
                  "torus is (see MODEL FILES)",
       .unset = "the torus",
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
  rows.push_back(selecting(kRunListRamps,
                           {.names = "--list-ramps",
                            .summary = "list the ramps and exit",
                            .details = "list the ramps with their glyphs and files, and exit"}));
  rows.push_back(number_into(&Options::fps, {kMinFps, kMaxFps},
                             {.names = "--fps",
                              .value_name = "N",
                              .summary = "frames per second",
                              .details = "frames per second",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(
      number_into(&Options::cell_aspect, {kMinCellAspect, kMaxCellAspect},
                  {.names = "--cell-aspect",
                   .value_name = "RATIO",
                   .summary = "cell height / width",
                   .details = "height / width of a terminal cell, so that circles look round",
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
                  .details = "a named bundle of the mode, the colour, the light, the ambient, the "
                             "specular and the ramp; classic is the seed's picture. The options "
                             "that set those one by one override it",
                  .unset = "each of those as its own option says",
                  .runs = kSettingRuns,
                  .config_key = true,
                  .completion = Completion::Choices,
                  .choices = names_of(looks(), &Look::name),
                  .read = read_look});
  rows.push_back(
      {.names = "--light",
       .value_name = "X,Y,Z|NAME",
       .kind = ValueKind::Numbers,
       .summary = "towards the light",
       .details = "the direction towards the light, or a preset of the l key by its name",
       .form = "X,Y,Z (x right, y up, z away; not 0,0,0)",
       .default_value =
           number_text(light.x) + "," + number_text(light.y) + "," + number_text(light.z),
       .runs = kSettingRuns,
       .config_key = true,
       .completion = Completion::Choices,
       .choices = names_of(light_presets(), &LightPreset::name),
       .read = read_light});
  rows.push_back(number_into(&DonutState::ambient, {0.0, 1.0},
                             {.names = "--ambient",
                              .value_name = "A",
                              .summary = "fill light from the viewer's side",
                              .details = "a fill light from the viewer's side, so that the side "
                                         "the light misses still shows its shape",
                              .unset = lights_ambient(),
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(number_into(&DonutState::specular, {0.0, 1.0},
                             {.names = "--specular",
                              .value_name = "S",
                              .summary = "strength of the highlight",
                              .details = "the strength of a specular highlight (Blinn-Phong)",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(on_off_into(&DonutState::shadows,
                             {.names = "--shadows",
                              .value_name = "on|off",
                              .summary = "the donut shades itself",
                              .details = "whether the donut shades itself: where another part of "
                                         "it blocks the light, the ambient fill alone",
                              .unset = "on in colour, off in monochrome",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(choice_into(&DonutState::projection,
                             names_of(kProjectionNames, &ProjectionName::name),
                             {.names = "--projection",
                              .value_name = "KIND",
                              .summary = "how the donut is projected",
                              .details = "how the donut is projected onto the screen",
                              .runs = kSettingRuns,
                              .config_key = true}));
  rows.push_back(choice_into(
      &DonutState::mode, names_of(render_modes(), &ModeSpec::name),
      {.names = "--mode",
       .value_name = "MODE",
       .summary = "how finely each cell is drawn",
       .details = "how finely each cell is drawn: the ramp's glyphs, or blocks or braille of "
                  "up to 2x4 pixels a cell (see MODES)",
       .runs = kSettingRuns,
       .config_key = true},
      nullptr, &Options::mode_origin));
  rows.push_back(choice_into(
      &DonutState::palette, names_of(colour_palettes(), &ColourPalette::name),
      {.names = "--colour",
       .alias = "--color",
       .value_name = "NAME",
       .summary = "colour by brightness",
       .details = "colour the picture by brightness (24-bit where the terminal has it, 256 or 8 "
                  "colours otherwise; with --dump, SGR colour sequences); unless a --colour or "
                  "NO_COLOR says otherwise, the picture is in fire where the terminal has 256 "
                  "colours or more (--dump stays plain), and --colour off gives the monochrome "
                  "picture",
       .runs = kSettingRuns,
       .config_key = true},
      find_palette));
  rows.push_back(
      {.names = "--palette",
       .value_name = "#RGB,...",
       .kind = ValueKind::Texts,
       .summary = "colour by a palette of your own",
       .details = "colour the picture by a palette of your own, in place of --colour's: 2 to 16 "
                  "anchor colours, dimmest first, joined in OKLCh as the built-in palettes are "
                  "(in the config file an array, palette = [\"#201000\", \"#ff8000\", "
                  "\"#ffffe0\"]); the c key calls it mine",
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
  rows.push_back(flag_into(&DonutState::paused,
                           {.names = "--paused",
                            .summary = "start paused",
                            .details = "start paused (--dump and --benchmark move on 1/fps a "
                                       "frame all the same)",
                            .runs = kSettingRuns,
                            .config_key = true}));
  rows.push_back(flag_off_into(
      &Options::mouse,
      {.names = "--no-mouse",
       .summary = "leave the mouse to the terminal",
       .details = "leave the mouse to the terminal (to select text, say): no mouse actions",
       .runs = kRunInteractive | kRunPrintConfig,
       .config_key = true}));
  rows.push_back(flag_into(&Options::screensaver,
                           {.names = "-s,--screensaver",
                            .summary = "a screensaver: any key or click quits",
                            .details = "a screensaver: no status line, no help, the rates "
                                       "wander, and any key or click quits (a resize does not)",
                            .runs = kRunInteractive}));
  rows.push_back(number_into(
      &Options::tour, {kMinTourSeconds, kMaxTourSeconds},
      {.names = "--tour",
       .value_name = "SECONDS",
       .summary = "a new mode, colour and light every SECONDS",
       .details = "move on through a tour of modes, colours and lights every SECONDS seconds, "
                  "switching halfway through a transition of a second (with -s or without)",
       .unset = std::to_string(kDefaultTourSeconds) + " with -s, else none",
       .runs = kRunInteractive}));
}

// The rows of the runs without a terminal, and of the files a run writes.
void add_output_rows(std::vector<OptionRow>& rows) {
  rows.push_back(selecting(
      kRunDump, {.names = "--dump",
                 .summary = "print a frame as text instead of running",
                 .details = "print one frame and exit: UTF-8 text, exactly H lines of W cells in "
                            "the --mode asked for, and with --colour (on the command line: not "
                            "the config file's) the SGR sequences that colour it as cat shows it "
                            "(24-bit when COLORTERM is truecolor or 24bit, else 256 colours); "
                            "works with stdout piped"}));
  rows.push_back(number_into(&Options::frames, {1, kMaxFrames},
                             {.names = "--frames",
                              .value_name = "N",
                              .summary = "with --dump: print the Nth frame",
                              .details = "with --dump: print the Nth frame, N-1 frames (of "
                                         "1/fps s) after the start",
                              .runs = kRunDump}));
  rows.push_back(
      {.names = "--size",
       .value_name = "WxH",
       .kind = ValueKind::Text,
       .summary = "with --dump or --benchmark: the frame size",
       .details = "with --dump or --benchmark: the frame size, from the smallest terminal that "
                  "shows a picture",
       .bounds = Bounds{kMinFrameWidth, kMaxFrameSide},
       .second_bounds = Bounds{kMinFrameHeight, kMaxFrameSide},
       .default_value = std::to_string(Options{}.width) + "x" + std::to_string(Options{}.height),
       .runs = kRunDump | kRunBenchmark,
       .runs_note = " (a terminal has its own size)",
       .read = read_size});
  rows.push_back(number_into(
      &Options::benchmark_frames, {1, kMaxBenchmarkFrames},
      selecting(kRunBenchmark,
                {.names = "--benchmark",
                 .value_name = "N",
                 .summary = "time N frames headless",
                 .details = "render N whole frames headless and print frames per second and the "
                            "median and 99th-percentile frame time; a run of more than two "
                            "seconds shows its progress on stderr when that is a terminal"})));
  rows.push_back(file_name_into(
      &Options::frame_log,
      {.names = "--frame-log",
       .summary = "write when each frame was drawn, in seconds",
       .details = "write the time of every frame drawn, in seconds, one per line (to measure "
                  "pacing); a regular file, created or emptied (never the config file, the --ramp "
                  "file or the --record file)",
       .runs = kRunInteractive}));
  rows.push_back(file_name_into(
      &Options::record,
      {.names = "--record",
       .summary = "record the run as an asciicast",
       .details = "record the run to FILE as an asciicast v2 recording (asciinema play FILE "
                  "replays it): every byte sent to the terminal but the switches of mouse "
                  "reports and bracketed paste, and the resizes; a regular file, created, or "
                  "replaced once the first frame is drawn (never the config file or the --ramp "
                  "file)",
       .runs = kRunInteractive}));
}

std::vector<OptionRow> build_table() {
  std::vector<OptionRow> rows;
  add_run_rows(rows);
  add_shape_rows(rows);
  add_look_rows(rows);
  add_manner_rows(rows);
  add_output_rows(rows);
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
