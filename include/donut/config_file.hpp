// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "donut/option_table.hpp"
#include "donut/options.hpp"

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

// The settings of a config file's `text` (TOML: `key = value` lines, read by CLI11's parser one
// line at a time), each key at most once. Throws InputError naming `source` and the line for an
// unknown key, an option that is not a config key, a malformed line or a key set twice.
std::vector<ConfigValue> parse_config(std::string_view text, const std::string& source);

// The config file at `path`; nothing when it is missing and not `required` (the default file).
std::optional<std::vector<ConfigValue>> read_config_file(const std::filesystem::path& path,
                                                         bool required);

// `key = value` for `text`, which `row`'s option has taken: what parse_config reads back as the
// same setting (numbers written as they read back exactly). Throws InputError naming `label`
// when the value cannot be written in a config file (a '#', both quotes, a control character).
std::string config_line(const OptionRow& row, const std::string& text, const std::string& label);

}  // namespace donut
