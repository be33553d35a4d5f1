// SPDX-License-Identifier: MIT
#include "donut/options/options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>

#include "donut/files/output_file.hpp"
#include "donut/input/keys.hpp"
#include "donut/options/config_file.hpp"
#include "donut/options/option_table.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/version.hpp"

namespace donut {
namespace {

std::string footer() {
  std::string text = "Keys while it runs (also on '?'):\n";
  for (const std::string& line : help_lines()) {
    text += "  " + line + "\n";
  }
  return text;
}

const OptionRow& row_named(std::string_view name) {
  return *find_option(name);
}

// The row behind a CLI11 option, by its long name.
const OptionRow* row_of(const CLI::Option* option) {
  return option->get_lnames().empty() ? nullptr : find_option("--" + option->get_lnames().front());
}

// --help shows another spelling with its option ("--colour,--color NAME"), not on a line of its
// own.
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option(const CLI::Option* option, bool positional) const override {
    const OptionRow* row = row_of(option);
    const bool alias = row != nullptr && row->long_name() != "--" + option->get_lnames().front();
    return alias ? "" : CLI::Formatter::make_option(option, positional);
  }
  std::string make_option_name(const CLI::Option* option, bool positional) const override {
    std::string name = CLI::Formatter::make_option_name(option, positional);
    if (const OptionRow* row = row_of(option); row != nullptr && !row->alias.empty()) {
      name += ",";
      name += row->alias;
    }
    return name;
  }
};

// A value for an option and where it came from, for the messages about it.
struct Setting {
  std::string text;   // for a flag, "true" or "false"
  std::string label;  // "--color", or "config file 'PATH', line 3: colour"
  bool from_file = false;
};
using Settings = std::map<const OptionRow*, Setting>;

// The option table as a CLI11 app: each spelling is an option that keeps what it was given.
class CommandLine {
 public:
  CommandLine() {
    // Help and version are modes like the others (see chosen_run), not CLI11's early exits.
    app_.set_help_flag();
    app_.footer(footer());
    app_.formatter(std::make_shared<HelpFormatter>());
    app_.get_formatter()->column_width(25);
    // Unknown arguments are answered below, with a suggestion; a repeated option takes the last.
    app_.allow_extras();
    app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    for (const OptionRow& row : option_table()) {
      add(row, std::string(row.names), row.help());
      if (!row.alias.empty()) {
        // Another spelling, its own option so that messages can say what was typed.
        add(row, std::string(row.alias), row.help());
      }
    }
  }

  // Throws CLI::ParseError.
  void parse(const std::vector<std::string>& args) {
    std::vector<const char*> argv;
    argv.reserve(args.size());
    for (const std::string& arg : args) {
      argv.push_back(arg.c_str());
    }
    app_.parse(static_cast<int>(argv.size()), argv.data());
  }

  const CLI::App& app() const { return app_; }

  bool given(const OptionRow& row) const {
    return std::any_of(spellings_.begin(), spellings_.end(), [&row](const Spelling& spelling) {
      return spelling.row == &row && spelling.option->count() > 0;
    });
  }

  // Given, and not a flag turned off: `--dump=false` asks for no dump.
  bool given_on(const OptionRow& row) const {
    return std::any_of(spellings_.begin(), spellings_.end(), [&row](const Spelling& spelling) {
      return spelling.row == &row && spelling.option->count() > 0 &&
             (row.kind != ValueKind::Flag || spelling.flag);
    });
  }

  // Every option given, each with the value of the spelling given last.
  Settings settings() const {
    Settings settings;
    for (const CLI::Option* option : app_.parse_order()) {
      const auto spelling =
          std::find_if(spellings_.begin(), spellings_.end(),
                       [option](const Spelling& s) { return s.option == option; });
      const OptionRow& row = *spelling->row;
      const std::string label = row.alias == spelling->name ? spelling->name : row.long_name();
      settings[&row] = {
          row.kind == ValueKind::Flag ? (spelling->flag ? "true" : "false") : spelling->text,
          label};
    }
    return settings;
  }

 private:
  struct Spelling {
    const OptionRow* row = nullptr;
    std::string name;
    CLI::Option* option = nullptr;
    std::string text;
    bool flag = false;
  };

  void add(const OptionRow& row, const std::string& names, const std::string& help) {
    Spelling& spelling = spellings_.emplace_back(Spelling{&row, names, nullptr, {}, false});
    if (row.kind == ValueKind::Flag) {
      spelling.option = app_.add_flag(names, spelling.flag, help);
      // As strict as the config file: CLI11 would also take yes, on, 1, -1 or 10.
      spelling.option->check(CLI::Validator(
          [](const std::string& value) {
            return value == "true" || value == "false"
                       ? std::string()
                       : "expects true or false, got " + in_quotes(value);
          },
          ""));
    } else {
      spelling.option = app_.add_option(names, spelling.text, help);
      spelling.option->type_name(std::string(row.value_name));
    }
  }

  CLI::App app_{"donut-tui: a lit, spinning ASCII torus you steer from the keyboard.", "donut-tui"};
  std::deque<Spelling> spellings_;  // a deque: the options keep pointers into it
};

// One rule for every command line: at most one mode, and only options that go with it.
Run chosen_run(const CommandLine& line, const Settings& given) {
  const OptionRow* chosen = nullptr;
  for (const Run run : kRuns) {
    for (const OptionRow& row : option_table()) {
      if (row.selects != run || !line.given_on(row)) {
        continue;
      }
      if (chosen != nullptr) {
        throw InputError(chosen->long_name() + " and " + row.long_name() +
                         " are separate modes; choose one");
      }
      chosen = &row;
    }
  }
  const auto run = chosen == nullptr ? kRunInteractive : static_cast<Run>(chosen->selects);
  for (const OptionRow& row : option_table()) {
    // A mode turned off (`--dump=false`) is no option of any run.
    const bool mode_off = row.selects != 0 && !line.given_on(row);
    if (!line.given(row) || (row.runs & run) != 0 || mode_off) {
      continue;
    }
    const std::string& name = given.at(&row).label;
    if (run == kRunHelp || run == kRunVersion) {
      throw InputError(run_names(run) + " takes no other options; leave out " + name);
    }
    throw InputError(name + " only applies to " + run_names(row.runs) + ", not to " +
                     run_names(run) + std::string(row.runs_note));
  }
  return run;
}

// The config file's settings join those of the command line, which override them. A ramp file
// named by a relative path is next to the config file. Returns the file read, if any.
std::optional<std::filesystem::path> add_config_file(Settings& settings,
                                                     const OptionEnvironment& environment) {
  const OptionRow& config = row_named("--config");
  std::optional<std::filesystem::path> path;
  const auto given = settings.find(&config);
  if (given != settings.end()) {
    Options unused;
    config.read(config, given->second.text, given->second.label, unused);
    path = given->second.text;
  } else {
    path = default_config_path(environment);
  }
  const auto values = path ? read_config_file(*path, given != settings.end()) : std::nullopt;
  if (!values) {
    return std::nullopt;
  }
  const OptionRow& ramp = row_named("--ramp");
  for (const ConfigValue& value : *values) {
    if (settings.count(value.row) > 0) {
      continue;
    }
    std::string text = value.text;
    if (value.row == &ramp && looks_like_ramp_path(text) &&
        std::filesystem::path(text).is_relative()) {
      text = (std::filesystem::absolute(*path).parent_path() / text).lexically_normal().string();
    }
    settings[value.row] = {text, config_location(path->string(), value.line) + value.row->key(),
                           true};
  }
  return path;
}

// --samples sets the counts that --density would scale: one of them, and the command line's
// over the file's.
void keep_samples_or_density(Settings& settings) {
  const auto samples = settings.find(&row_named("--samples"));
  const auto density = settings.find(&row_named("--density"));
  if (samples == settings.end() || density == settings.end()) {
    return;
  }
  if (samples->second.from_file != density->second.from_file) {
    settings.erase(samples->second.from_file ? samples : density);
    return;
  }
  const std::string leave_out =
      density->second.from_file ? density->first->key() : density->second.label;
  throw InputError(samples->second.label + " sets the counts exactly; leave out " + leave_out);
}

// --radius and --shape torus:R=... both set the torus's R: one of them, and the command line's
// over the file's (the file's R= left out of its --shape, or its --radius left out).
void keep_one_radius(Settings& settings) {
  const auto radius = settings.find(&row_named("--radius"));
  const auto shape = settings.find(&row_named("--shape"));
  const SurfaceSpec& torus = surface_table()[0];
  const std::string prefix = std::string(torus.name) + ":";
  if (radius == settings.end() || shape == settings.end() ||
      shape->second.text.rfind(prefix, 0) != 0) {
    return;
  }
  std::string others;  // the --shape pairs but R's
  bool sets_radius = false;
  std::string rest = shape->second.text.substr(prefix.size());
  for (std::size_t comma = 0; comma != std::string::npos;) {
    comma = rest.find(',');
    const std::string pair = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    if (pair.substr(0, pair.find('=')) == torus.parameters[0].key) {
      sets_radius = true;
    } else {
      others += others.empty() ? "" : ",";
      others += pair;
    }
  }
  if (!sets_radius) {
    return;
  }
  if (radius->second.from_file != shape->second.from_file) {
    if (radius->second.from_file) {
      settings.erase(radius);
    } else {
      shape->second.text = others.empty() ? std::string(torus.name) : prefix + others;
    }
    return;
  }
  throw InputError(radius->second.label + " and " + shape->second.label + " " +
                   std::string(torus.parameters[0].key) +
                   "= both set the torus's major radius; give one of them");
}

// The ramp as --print-config writes it: a file (named by a path, or by a bare name that no ramp
// of the library has) by its absolute path, so that it is the same file wherever the config file
// goes; a name as it is.
std::string printed_ramp(const Setting& setting, const std::string& program) {
  const std::string& value = setting.text;
  bool file = looks_like_ramp_path(value);
  if (std::error_code error; !file && std::filesystem::exists(value, error)) {
    // A name of the library wins a tie with a file, as --ramp has it.
    const FoundRamps found = find_ramps(value, current_executable(program), setting.label);
    file = found.library[found.asked].source() == value;
  }
  return file ? std::filesystem::absolute(value).lexically_normal().string() : value;
}

// --print-config's text: every config key, as `key = value` where it is set, else commented
// out with its default (or what happens without it).
std::string printed_config(const Settings& settings, bool colour_off_for_no_color,
                           const std::string& program) {
  std::string text = "# donut-tui " + std::string(kVersion) +
                     " settings, as donut-tui --print-config writes them: the keys set, and the\n"
                     "# others commented out with their defaults. The command line overrides "
                     "them.\n";
  for (const OptionRow& row : option_table()) {
    if (!row.config_key) {
      continue;
    }
    text += "\n# " + row.help() + "\n";
    const auto setting = settings.find(&row);
    if (setting == settings.end()) {
      const std::string fallback = row.kind == ValueKind::Flag ? "false" : row.default_value;
      text += fallback.empty() ? "# " + row.key() + " is not set (" + row.unset + ")\n"
                               : "# " + config_line(row, fallback, row.long_name()) + "\n";
      continue;
    }
    std::string value = &row == &row_named("--ramp") ? printed_ramp(setting->second, program)
                                                     : setting->second.text;
    if (&row == &row_named("--model")) {
      // By its absolute path, as a ramp file: the same file wherever the config is read from.
      value = std::filesystem::absolute(value).lexically_normal().string();
    }
    text += config_line(row, value, setting->second.label) + "\n";
    if (&row == &row_named("--colour") && colour_off_for_no_color) {
      text += "# (NO_COLOR is set: no colour while it is)\n";
    }
  }
  return text;
}

// The palette the colour settings ask for, read: --palette is in place of --colour's palette,
// but not of --colour off (monochrome), the command line's over the config file's either way.
// NO_COLOR turns off a colour that only the file asks for (by --colour, --palette or a look); one
// asked for on the command line stays. So does --dump, whose text goes to files and pipes:
// coloured only when its command line says. Returns whether NO_COLOR turned one off.
bool settle_colour(const Settings& settings, Run run, const OptionEnvironment& environment,
                   Options& options) {
  const OptionRow& colour_row = row_named("--colour");
  const auto colour = settings.find(&colour_row);
  const auto own_palette = settings.find(&row_named("--palette"));
  if (colour != settings.end() && own_palette != settings.end() &&
      (colour->second.from_file == own_palette->second.from_file
           ? find_palette(colour->second.text) == kPaletteOff
           : !colour->second.from_file)) {
    colour_row.read(colour_row, colour->second.text, colour->second.label, options);
  }
  bool in_file = false;
  bool on_line = false;
  for (const auto& setting : {colour, own_palette, settings.find(&row_named("--look"))}) {
    if (setting != settings.end()) {
      (setting->second.from_file ? in_file : on_line) = true;
    }
  }
  const bool only_in_file = in_file && !on_line;
  if (only_in_file && (environment.no_color || run == kRunDump)) {
    options.start.palette = kPaletteOff;  // read all the same: a bad name is an error
  }
  return only_in_file && environment.no_color;
}

Options options_from(Settings settings, Run run, const OptionEnvironment& environment,
                     const std::string& program) {
  keep_samples_or_density(settings);
  keep_one_radius(settings);
  Options options;
  options.run = run;
  for (const OptionRow& row : option_table()) {
    const auto setting = settings.find(&row);
    if (setting != settings.end() && row.read != nullptr) {
      row.read(row, setting->second.text, setting->second.label, options);
    }
  }
  const bool colour_off_for_no_color = settle_colour(settings, run, environment, options);
  options.dump_depth = environment.direct_colour ? ColourDepth::Direct : ColourDepth::Indexed;
  // A look brings its own colour, or none (classic).
  options.colour_by_default = !settings.contains(&row_named("--colour")) &&
                              !settings.contains(&row_named("--palette")) &&
                              !settings.contains(&row_named("--look")) && !environment.no_color;
  // --model's mesh is one more shape, the one drawn first unless the command line names another;
  // either pins the tour to its shape.
  const auto shape = settings.find(&row_named("--shape"));
  if (!options.model.empty() && (shape == settings.end() || shape->second.from_file)) {
    options.start.shape = surface_table().size();
  }
  options.shape_pinned = !options.model.empty() || shape != settings.end();
  if (run == kRunPrintConfig) {
    options.printed_config = printed_config(settings, colour_off_for_no_color, program);
  }
  return options;
}

// --record and --frame-log create or empty their files: never the config file, nor each other's
// (nor a ramp's file: refuse_overwriting_ramps, once the ramps are found); --print-config's
// standard output is not the config file either.
void refuse_overwriting_inputs(const Options& options,
                               const std::optional<std::filesystem::path>& config_file) {
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--record", &options.record}, {"--frame-log", &options.frame_log}};
  std::vector<std::pair<std::string, std::string>> taken;  // (what, path)
  if (config_file) {
    taken.emplace_back("the config file", config_file->string());
    // `--print-config >> config.toml` would add a second set of keys. (With `>` the shell has
    // emptied the file already, so nothing is left to lose: that is how one is made.)
    std::error_code error;
    if (options.printed_config && same_file("/dev/stdout", config_file->string()) &&
        std::filesystem::file_size(*config_file, error) > 0 && !error) {
      throw InputError("--print-config would add to the config file it reads, " +
                       in_quotes(config_file->string()) +
                       "; write to another file and move that over it");
    }
  }
  for (const auto& [option, path] : outputs) {
    if (path->empty()) {
      continue;
    }
    for (const auto& [what, other] : taken) {
      if (same_file(*path, other)) {
        throw InputError(std::string(option) + " " + in_quotes(*path) + " is " + what +
                         ", which it would overwrite; name another file");
      }
    }
    taken.emplace_back("the " + std::string(option) + " file", *path);
  }
}

// What to say about an argument CLI11 did not take: an unknown option (and the nearest known
// one), or a stray value, most often the second part of a list written with spaces.
std::string unexpected_argument(const std::string& argument, const CLI::App& app) {
  if (argument.rfind('-', 0) != 0) {
    return "unexpected argument " + in_quotes(argument) +
           "; each option takes one value, and lists take commas, like --rates 1,0.5,0";
  }
  const std::string name = argument.substr(0, argument.find('='));
  std::vector<std::string> known;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& long_name : option->get_lnames()) {
      known.push_back("--" + long_name);
    }
  }
  std::string nearest = nearest_name(name, known);
  // -S for -s (tty-clock's and cbonsai's screensaver flag is a capital): the other case.
  if (name.size() == 2 && std::isalpha(static_cast<unsigned char>(name[1])) != 0) {
    const char letter = name[1];
    const std::string other(1, static_cast<char>(std::isupper(static_cast<unsigned char>(letter))
                                                     ? std::tolower(letter)
                                                     : std::toupper(letter)));
    for (const CLI::Option* option : app.get_options()) {
      const std::vector<std::string>& short_names = option->get_snames();
      if (std::find(short_names.begin(), short_names.end(), other) != short_names.end()) {
        nearest = "-" + other;
        if (!option->get_lnames().empty()) {
          nearest += " (--" + option->get_lnames().front() + ")";
        }
      }
    }
  }
  return "unknown option " + in_quotes(name) +
         (nearest.empty() ? "" : "; did you mean " + nearest + "?") +
         " (donut-tui --help lists them)";
}

}  // namespace

OptionEnvironment OptionEnvironment::of_this_process() {
  const auto variable = [](const char* name) {
    const char* value = std::getenv(name);
    return std::string(value == nullptr ? "" : value);
  };
  return {variable("XDG_CONFIG_HOME"), variable("HOME"), !variable("NO_COLOR").empty(),
          announces_direct_colour(variable("COLORTERM").c_str())};
}

std::string_view version() {
  return kVersion;
}

std::variant<Options, EarlyExit> parse_command_line(const std::vector<std::string>& args,
                                                    const OptionEnvironment& environment) {
  const auto refuse = [](const std::string& message) {
    return EarlyExit{kExitUsage, "", "donut-tui: " + printable(message) + "\n"};
  };
  CommandLine line;
  try {
    line.parse(args);
  } catch (const CLI::ParseError& error) {
    return refuse(std::string(error.what()) + "; see donut-tui --help");
  }
  if (!line.app().remaining().empty()) {
    return refuse(unexpected_argument(line.app().remaining().front(), line.app()));
  }
  try {
    Settings settings = line.settings();
    const Run run = chosen_run(line, settings);
    switch (run) {
      case kRunHelp: return EarlyExit{0, line.app().help(), ""};
      case kRunVersion: return EarlyExit{0, "donut-tui " + std::string(kVersion) + "\n", ""};
      default: break;
    }
    const auto config_file = add_config_file(settings, environment);
    Options options = options_from(std::move(settings), run, environment, args.at(0));
    refuse_overwriting_inputs(options, config_file);
    return options;
  } catch (const InputError& error) {
    return refuse(error.what());
  }
}

}  // namespace donut
