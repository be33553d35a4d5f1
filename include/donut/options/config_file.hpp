// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "donut/options/option_table.hpp"
#include "donut/options/options.hpp"

namespace donut {

inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{64} * 1024;

// Where the settings are when --config does not say: $XDG_CONFIG_HOME/donut-tui/config.toml, or
// $HOME/.config/donut-tui/config.toml when that is unset, empty or relative (as the XDG base
// directory spec has it); none without either.
std::optional<std::filesystem::path> default_config_path(const OptionEnvironment& environment);

// One setting of a config file.
struct ConfigValue {
  const OptionRow* row = nullptr;
  std::string text;  // as the option takes it on the command line: an array's items joined by ','
  std::size_t line = 0;
};

// "config file 'PATH', line 3: ", which messages about a setting start with.
std::string config_location(const std::string& source, std::size_t line);

// The settings of a config file's `text`, read by a TOML parser (toml++): top-level keys only,
// each at most once, in the order of their lines. Throws InputError naming `source` and the line
// for a file that is not TOML (one line: what is wrong and what to do), a line end that is a
// carriage return alone, an unknown key (with the nearest one), an option that is not a config
// key, a section, a key set twice (as colour and color) or a value of a type the option does not
// take.
std::vector<ConfigValue> parse_config(std::string_view text, const std::string& source);

// Whether an errno from looking for a file means that there is none (ENOENT, ENOTDIR), rather
// than that it could not be looked at (EACCES, ELOOP, ...).
bool names_no_file(int error);

// The config file at `path`; nothing when it is not there and not `required` (the default
// file). Throws InputError naming the file when it is there (or might be) but cannot be read.
std::optional<std::vector<ConfigValue>> read_config_file(const std::filesystem::path& path,
                                                         bool required);

// `key = value` for `text`, which `row`'s option has taken: what parse_config reads back as the
// same setting (numbers written as they read back exactly, a text as a TOML basic string with
// its quotes, backslashes and control characters escaped). Throws InputError naming `label` when
// the value cannot be written in a config file: a text that is not UTF-8.
std::string config_line(const OptionRow& row, const std::string& text, const std::string& label);

}  // namespace donut
