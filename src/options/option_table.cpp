// SPDX-License-Identifier: MIT
#include "donut/options/option_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/scene/sampling.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

namespace donut {
namespace {

std::string list_text(std::initializer_list<double> values) {
  std::string text;
  for (const double value : values) {
    if (!text.empty()) {
      text += ',';
    }
    text += number_text(value);
  }
  return text;
}

std::string range_text(const Bounds& bounds) {
  return number_text(bounds.low) + " to " + number_text(bounds.high);
}

// "a, b or c"
std::string either(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return text;
}

// "a, b, c", as the messages about a name list them.
std::string comma_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

void require_range(double value, const Bounds& bounds, const std::string& option,
                   std::string_view text) {
  if (value < bounds.low || value > bounds.high) {
    throw InputError(option + " " + std::string(text) + " is out of range; use " +
                     range_text(bounds));
  }
}

bool read_flag(const std::string& text, const std::string& label) {
  if (text != "true" && text != "false") {
    throw InputError(label + " expects true or false, got " + in_quotes(text));
  }
  return text == "true";
}

std::string read_file_name(const std::string& text, const std::string& label) {
  if (text.empty()) {
    throw InputError(label + " needs a file name");
  }
  return text;
}

// The field a reader fills: one of Options', or one of the start state's.
template <class T>
T& field(Options& options, T Options::*member) {
  return options.*member;
}
template <class T>
T& field(Options& options, T DonutState::*member) {
  return options.start.*member;
}

// Readers made from the field they fill, for the rows whose value goes straight into one: a
// number within the row's bounds, a whole one, a flag (or its opposite, for a --no- option), a
// file name.
template <auto Member>
void number_into(const OptionRow& row, const std::string& text, const std::string& label,
                 Options& options) {
  field(options, Member) = row.number(text, label);
}
template <auto Member>
void integer_into(const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
  field(options, Member) = row.integer(text, label);
}
template <auto Member>
void flag_into(const OptionRow&, const std::string& text, const std::string& label,
               Options& options) {
  field(options, Member) = read_flag(text, label);
}
template <auto Member>
void flag_off_into(const OptionRow&, const std::string& text, const std::string& label,
                   Options& options) {
  field(options, Member) = !read_flag(text, label);
}
template <auto Member>
void file_name_into(const OptionRow&, const std::string& text, const std::string& label,
                    Options& options) {
  field(options, Member) = read_file_name(text, label);
}

constexpr std::array<std::pair<std::string_view, Projection>, 2> kProjections = {
    {{"perspective", Projection::Perspective}, {"orthographic", Projection::Orthographic}}};

std::vector<std::string> projection_names() {
  std::vector<std::string> names;
  names.reserve(kProjections.size());
  for (const auto& [name, projection] : kProjections) {
    names.emplace_back(name);
  }
  return names;
}

std::string projection_name(Projection wanted) {
  for (const auto& [name, projection] : kProjections) {
    if (projection == wanted) {
      return std::string(name);
    }
  }
  return "?";
}

std::vector<std::string> mode_names() {
  std::vector<std::string> names;
  for (const ModeSpec& spec : render_modes()) {
    names.emplace_back(spec.name);
  }
  return names;
}

std::vector<std::string> palette_names() {
  std::vector<std::string> names;
  for (const ColourPalette& palette : colour_palettes()) {
    names.emplace_back(palette.name);
  }
  return names;
}

std::vector<std::string> light_names() {
  std::vector<std::string> names;
  for (const LightPreset& preset : light_presets()) {
    names.emplace_back(preset.name);
  }
  return names;
}

// "0, or 0.35 for behind": the ambient light the presets bring.
std::string preset_ambients() {
  std::string text = "0";
  for (const LightPreset& preset : light_presets()) {
    if (preset.ambient != 0.0) {
      text += ", or " + number_text(preset.ambient) + " for " + std::string(preset.name);
    }
  }
  return text;
}

void read_light(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options) {
  DonutState& start = options.start;
  if (text.find(',') == std::string::npos) {
    const auto& presets = light_presets();
    const auto preset = std::find_if(presets.begin(), presets.end(),
                                     [&text](const LightPreset& p) { return p.name == text; });
    if (preset == presets.end()) {
      throw InputError(label + " " + in_quotes(text) + " is unknown; use X,Y,Z or one of " +
                       comma_list(row.choices));
    }
    start.toward_light = preset->toward;
    start.light = static_cast<int>(preset - presets.begin());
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
  // The smallest is the smallest terminal that shows a picture.
  if (width < kMinFrameWidth || height < kMinFrameHeight || width > kMaxFrameSide ||
      height > kMaxFrameSide) {
    throw InputError(label + " " + text + " is out of range; use " + row.range);
  }
  options.width = width;
  options.height = height;
}

// A name from `names`, at its index; else the message the option gives for an unknown one.
std::size_t read_choice(const OptionRow& row, const std::string& text, const std::string& label,
                        std::size_t found) {
  if (found >= row.choices.size()) {
    const std::string use =
        row.choices.size() == 2 ? either(row.choices) : "one of " + comma_list(row.choices);
    throw InputError(label + " " + in_quotes(text) + " is unknown; use " + use);
  }
  return found;
}

std::size_t index_of(const std::vector<std::string>& names, const std::string& text) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), text) - names.begin());
}

constexpr unsigned kSettingRuns = kDrawingRuns | kRunPrintConfig;

std::vector<OptionRow> build_table() {
  const Options defaults;
  const DonutState& start = defaults.start;
  const AngularRates& rates = start.rates;
  const EulerAngles& angles = start.angles;
  const Vec3d& light = start.toward_light;
  std::vector<OptionRow> rows;
  const auto add = [&rows](OptionRow row) { rows.push_back(std::move(row)); };
  const auto with_bounds = [](OptionRow row, Bounds bounds, const std::string& prefix = "",
                              const std::string& note = "") {
    row.bounds = bounds;
    row.range = prefix + range_text(bounds) + note;
    return row;
  };

  add({.names = "-h,--help",
       .summary = "print this help and exit",
       .details = "print the options and the keys, and exit",
       .runs = kRunHelp,
       .selects = kRunHelp});
  add({.names = "--version",
       .summary = "print the version and exit",
       .runs = kRunVersion,
       .selects = kRunVersion});
  add({.names = "--config",
       .value_name = "FILE",
       .kind = ValueKind::Text,
       .summary = "read the settings from FILE",
       .details = "read the settings from FILE instead of the usual config file; FILE must "
                  "exist",
       .unset = "~/.config/donut-tui/config.toml",
       .runs = kDrawingRuns | kRunListRamps | kRunPrintConfig,
       .completion = Completion::Files,
       .read = [](const OptionRow&, const std::string& text, const std::string& label, Options&) {
         read_file_name(text, label);
       }});
  add({.names = "--print-config",
       .summary = "print the settings as a config file and exit",
       .details = "print the settings (the config file's, then the command line's) as a config "
                  "file, and exit",
       .runs = kRunPrintConfig,
       .selects = kRunPrintConfig});
  add(with_bounds({.names = "--rates",
                   .value_name = "A,B,G",
                   .kind = ValueKind::Numbers,
                   .summary = "rad/s about x,y,z",
                   .details = "rotation rates about x, y and z in rad/s",
                   .default_value = list_text({rates.alpha, rates.beta, rates.gamma}),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read =
                       [](const OptionRow& row, const std::string& text, const std::string& label,
                          Options& options) {
                         const auto values = row.numbers(text, 3, label);
                         options.start.rates = {values[0], values[1], values[2]};
                       }},
                  {-kMaxRate, kMaxRate}, "each "));
  add({.names = "--angles",
       .value_name = "A,B,G",
       .kind = ValueKind::Numbers,
       .summary = "start angles about x,y,z in radians",
       .details = "start angles about x, y and z in radians (0,0,0 is face-on)",
       .default_value = list_text({angles.alpha, angles.beta, angles.gamma}),
       .runs = kSettingRuns,
       .config_key = true,
       .read = [](const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
         const auto values = row.numbers(text, 3, label);
         options.start.angles = wrapped({values[0], values[1], values[2]});
       }});
  add(with_bounds({.names = "--radius",
                   .value_name = "R",
                   .kind = ValueKind::Number,
                   .summary = "major radius (the tube's is 1)",
                   .details = "the major radius; the tube radius is 1",
                   .default_value = number_text(start.major_radius),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = number_into<&DonutState::major_radius>},
                  {kMinMajorRadius, kMaxMajorRadius}));
  add(with_bounds({.names = "--density",
                   .value_name = "D",
                   .kind = ValueKind::Number,
                   .summary = "sampling density times automatic",
                   .details = "linear sampling density, times the automatic one",
                   .default_value = number_text(start.density),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = number_into<&DonutState::density>},
                  {kMinDensity, kMaxDensity}));
  add(with_bounds({.names = "--samples",
                   .value_name = "TxP",
                   .kind = ValueKind::Text,
                   .summary = "exact samples around the ring x the tube",
                   .details = "exact sample counts: T around the ring (theta), P around the tube "
                              "(phi); not with --density",
                   .unset = "automatic",
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = read_samples},
                  {4, kMaxSamplesPerCircle}, "each ",
                  ", at most " + std::to_string(kMaxSamples) + " in all"));
  add({.names = "--ramp",
       .value_name = "NAME|PATH",
       .kind = ValueKind::Text,
       .summary = "a ramp from --list-ramps, or a ramp file",
       .default_value = defaults.ramp,
       .runs = kSettingRuns | kRunListRamps,
       .config_key = true,
       .completion = Completion::Ramps,
       .read = [](const OptionRow&, const std::string& text, const std::string& label,
                  Options& options) {
         options.ramp = text;
         options.ramp_origin = label;
       }});
  add({.names = "--list-ramps",
       .summary = "list the ramps and exit",
       .details = "list the ramps with their glyphs and files, and exit",
       .runs = kRunListRamps,
       .selects = kRunListRamps,
       .read = flag_into<&Options::list_ramps>});
  add(with_bounds({.names = "--fps",
                   .value_name = "N",
                   .kind = ValueKind::Number,
                   .summary = "frames per second",
                   .details = "frames per second",
                   .default_value = std::to_string(defaults.fps),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = integer_into<&Options::fps>},
                  {kMinFps, kMaxFps}));
  add(with_bounds({.names = "--cell-aspect",
                   .value_name = "RATIO",
                   .kind = ValueKind::Number,
                   .summary = "cell height / width",
                   .details = "height / width of a terminal cell, so that circles look round",
                   .default_value = number_text(defaults.cell_aspect),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = number_into<&Options::cell_aspect>},
                  {kMinCellAspect, kMaxCellAspect}));
  add({.names = "--light",
       .value_name = "X,Y,Z|NAME",
       .kind = ValueKind::Numbers,
       .summary = "towards the light",
       .details = "the direction towards the light, or a preset of the l key by its name",
       .range = "X,Y,Z (x right, y up, z away; not 0,0,0), or " + either(light_names()),
       .default_value = list_text({light.x, light.y, light.z}),
       .runs = kSettingRuns,
       .config_key = true,
       .completion = Completion::Choices,
       .choices = light_names(),
       .read = read_light});
  add(with_bounds({.names = "--ambient",
                   .value_name = "A",
                   .kind = ValueKind::Number,
                   .summary = "fill light from the viewer's side",
                   .details = "a fill light from the viewer's side, so that the side the light "
                              "misses still shows its shape",
                   .unset = preset_ambients(),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = number_into<&DonutState::ambient>},
                  {0.0, 1.0}));
  add(with_bounds({.names = "--specular",
                   .value_name = "S",
                   .kind = ValueKind::Number,
                   .summary = "strength of the highlight",
                   .details = "the strength of a specular highlight (Blinn-Phong)",
                   .default_value = number_text(start.specular),
                   .runs = kSettingRuns,
                   .config_key = true,
                   .read = number_into<&DonutState::specular>},
                  {0.0, 1.0}));
  add({.names = "--projection",
       .value_name = "KIND",
       .kind = ValueKind::Text,
       .summary = "how the donut is projected",
       .details = "how the donut is projected onto the screen",
       .range = either(projection_names()),
       .default_value = projection_name(start.projection),
       .runs = kSettingRuns,
       .config_key = true,
       .completion = Completion::Choices,
       .choices = projection_names(),
       .read = [](const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
         const std::size_t at = read_choice(row, text, label, index_of(row.choices, text));
         options.start.projection = kProjections.at(at).second;
       }});
  add({.names = "--mode",
       .value_name = "MODE",
       .kind = ValueKind::Text,
       .summary = "how finely each cell is drawn",
       .details = "how finely each cell is drawn: the ramp's glyphs, or blocks or braille of "
                  "up to 2x4 pixels a cell (see MODES)",
       .range = either(mode_names()),
       .default_value = std::string(mode_spec(start.mode).name),
       .runs = kSettingRuns,
       .config_key = true,
       .completion = Completion::Choices,
       .choices = mode_names(),
       .read = [](const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
         read_choice(row, text, label, index_of(row.choices, text));
         options.start.mode = *find_mode(text);
         options.mode_origin = label;
       }});
  add({.names = "--colour",
       .alias = "--color",
       .value_name = "NAME",
       .kind = ValueKind::Text,
       .summary = "colour by brightness",
       .details = "colour the picture by brightness (24-bit where the terminal has it, 256 or 8 "
                  "colours otherwise; with --dump, SGR colour sequences); unless a --colour or "
                  "NO_COLOR says otherwise, the picture is in fire where the terminal has 256 "
                  "colours or more (--dump stays plain), and --colour off gives the monochrome "
                  "picture",
       .range = either(palette_names()),
       .default_value = std::string(colour_palettes().at(start.palette).name),
       .runs = kSettingRuns,
       .config_key = true,
       .completion = Completion::Choices,
       .choices = palette_names(),
       .read = [](const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
         options.start.palette = read_choice(row, text, label, find_palette(text));
       }});
  add({.names = "--no-hud",
       .summary = "start without the status line",
       .runs = kSettingRuns,
       .config_key = true,
       .read = flag_off_into<&Options::status_line>});
  add({.names = "--paused",
       .summary = "start paused",
       .details = "start paused (--dump and --benchmark move on 1/fps a frame all the same)",
       .runs = kSettingRuns,
       .config_key = true,
       .read = flag_into<&DonutState::paused>});
  add({.names = "--no-mouse",
       .summary = "leave the mouse to the terminal",
       .details = "leave the mouse to the terminal (to select text, say): no mouse actions",
       .runs = kRunInteractive | kRunPrintConfig,
       .config_key = true,
       .read = flag_off_into<&Options::mouse>});
  add({.names = "-s,--screensaver",
       .summary = "a screensaver: any key or click quits",
       .details = "a screensaver: no status line, no help, the rates wander, and any key or click "
                  "quits (a resize does not)",
       .runs = kRunInteractive,
       .read = flag_into<&Options::screensaver>});
  add({.names = "--dump",
       .summary = "print a frame as text instead of running",
       .details = "print one frame and exit: UTF-8 text, exactly H lines of W cells in the --mode "
                  "asked for, and with --colour (on the command line: not the config file's) the "
                  "SGR sequences that colour it as cat shows it "
                  "(24-bit when COLORTERM is truecolor or 24bit, else 256 colours); works with "
                  "stdout piped",
       .runs = kRunDump,
       .selects = kRunDump,
       .read = flag_into<&Options::dump>});
  add(with_bounds({.names = "--frames",
                   .value_name = "N",
                   .kind = ValueKind::Number,
                   .summary = "with --dump: print the Nth frame",
                   .details = "with --dump: print the Nth frame, N-1 frames (of 1/fps s) after "
                              "the start",
                   .default_value = std::to_string(defaults.frames),
                   .runs = kRunDump,
                   .read = integer_into<&Options::frames>},
                  {1, kMaxFrames}));
  add({.names = "--size",
       .value_name = "WxH",
       .kind = ValueKind::Text,
       .summary = "with --dump or --benchmark: the frame size",
       .details = "with --dump or --benchmark: the frame size, from the smallest terminal that "
                  "shows a picture",
       .range = std::to_string(kMinFrameWidth) + "x" + std::to_string(kMinFrameHeight) + " to " +
                std::to_string(kMaxFrameSide) + "x" + std::to_string(kMaxFrameSide),
       .default_value = std::to_string(defaults.width) + "x" + std::to_string(defaults.height),
       .runs = kRunDump | kRunBenchmark,
       .runs_note = " (a terminal has its own size)",
       .read = read_size});
  add(with_bounds({.names = "--benchmark",
                   .value_name = "N",
                   .kind = ValueKind::Number,
                   .summary = "time N frames headless",
                   .details = "render N whole frames headless and print frames per second and "
                              "the median and 99th-percentile frame time; a run of more than two "
                              "seconds shows its progress on stderr when that is a terminal",
                   .runs = kRunBenchmark,
                   .selects = kRunBenchmark,
                   .read = integer_into<&Options::benchmark_frames>},
                  {1, kMaxBenchmarkFrames}));
  add({.names = "--frame-log",
       .value_name = "FILE",
       .kind = ValueKind::Text,
       .summary = "write when each frame was drawn, in seconds",
       .details = "write the time of every frame drawn, in seconds, one per line (to measure "
                  "pacing); a regular file, created or emptied (never the config file, the --ramp "
                  "file or the --record file)",
       .runs = kRunInteractive,
       .completion = Completion::Files,
       .read = file_name_into<&Options::frame_log>});
  add({.names = "--record",
       .value_name = "FILE",
       .kind = ValueKind::Text,
       .summary = "record the run as an asciicast",
       .details = "record the run to FILE as an asciicast v2 recording (asciinema play FILE "
                  "replays it): every byte sent to the terminal but the switches of mouse "
                  "reports and bracketed paste, and the resizes; a regular file, created, or "
                  "replaced once the first frame is drawn (never the config file or the --ramp "
                  "file)",
       .runs = kRunInteractive,
       .completion = Completion::Files,
       .read = file_name_into<&Options::record>});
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

std::string OptionRow::help() const {
  std::string text = summary;
  if (!range.empty()) {
    text += (choices.empty() ? ", " : ": ") + range;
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
