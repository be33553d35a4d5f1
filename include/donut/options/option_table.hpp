// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "donut/options/options.hpp"

namespace donut {

// How a value is written on the command line and in the config file.
enum class ValueKind {
  Flag,     // nothing on the command line (or =true, =false); true or false in the file
  Number,   // one number; bare in the file
  Numbers,  // numbers separated by commas; an array in the file (a preset's name for --light)
  Text,     // a name, a path or a size like 80x24; a string in the file
};

// What the shell offers for the value.
enum class Completion { None, Choices, Ramps, Files };

struct Bounds {
  double low;
  double high;
};

// One option: --help, the man page, the README's table, the config file, the shell completion
// and the parser all read it.
struct OptionRow {
  std::string_view names{};       // as CLI11 takes them: "--radius", "-s,--screensaver"
  std::string_view alias{};       // another spelling of the long name ("--color"), or empty
  std::string_view value_name{};  // the value's name in --help ("A,B,G"); empty for a flag
  ValueKind kind = ValueKind::Flag;
  std::string summary{};  // for --help
  std::string details{};  // for the man page and the README; empty: the summary
  std::string form{};     // what the value looks like, where its bounds and choices do not say
  std::optional<Bounds> bounds{};         // each number's, where there are any
  std::optional<Bounds> second_bounds{};  // a pair's second number's (H of WxH), where it differs
  std::string range_note{};               // what limits the value besides its bounds
  std::string default_value{};   // as the option is written ("2"); empty when there is none
  std::string unset{};           // what happens without it when there is no default
  unsigned runs = 0;             // the runs it goes with
  std::string_view runs_note{};  // why not the others, when that helps
  unsigned selects = 0;          // the run it asks for, for a mode option
  bool config_key = false;       // a config file may set it
  Completion completion = Completion::None;
  std::vector<std::string> choices{};  // the names it takes (the completion offers them)
  // Reads `text` (for a flag, "true" or "false") into `options`; InputError messages name the
  // option as `label`.
  std::function<void(const OptionRow& row, const std::string& text, const std::string& label,
                     Options& options)>
      read{};

  std::vector<std::string> spellings() const;  // {"-s", "--screensaver"}, {"--colour", "--color"}
  std::string long_name() const;               // "--screensaver"
  std::string key() const;   // in the config file: the long name without its dashes
  std::string help() const;  // summary, range and default, as --help shows them
  // The values it takes ("1 to 10", "each -50 to 50", "12x5 to 1000x1000", "a or b"), from its
  // form, bounds and choices; empty when any will do.
  std::string range() const;

  // The value checked against `bounds`; InputError otherwise.
  double number(const std::string& text, const std::string& label) const;
  int integer(const std::string& text, const std::string& label) const;
  std::vector<double> numbers(const std::string& text, std::size_t count,
                              const std::string& label) const;
};

// Every option, in --help's order.
const std::vector<OptionRow>& option_table();
// The row with this name (any spelling, with its dashes), or nullptr.
const OptionRow* find_option(std::string_view name);
// The row with this config key ("radius", "colour" or "color"), or nullptr.
const OptionRow* find_config_key(std::string_view key);

// "the interactive run", "--dump and --benchmark".
std::string run_names(unsigned runs);

// Numbers as the options write them: whole ones in full, others as short as they read back.
std::string number_text(double value);

// The one of `known` closest to `name`, within two edits, or empty: for "did you mean".
std::string nearest_name(std::string_view name, const std::vector<std::string>& known);

}  // namespace donut
