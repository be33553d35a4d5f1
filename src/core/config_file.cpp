// SPDX-License-Identifier: MIT
#include "donut/config_file.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include "donut/input_error.hpp"
#include "donut/printable.hpp"
#include "donut/text_file.hpp"

namespace donut {
namespace {

bool is_quote(char c) {
  return c == '"' || c == '\'';
}

// One line's setting, as CLI11 reads it: the option and the values.
struct LineSetting {
  const OptionRow* row = nullptr;
  std::vector<std::string> values;
};

// Every option's long names as a CLI11 app reads them from a config file: CLI11 finds the key,
// refuses the options that are not config keys, and splits arrays and quotes.
class ConfigReader {
 public:
  ConfigReader() {
    app_.set_help_flag();
    app_.allow_config_extras(CLI::config_extras_mode::error);
    for (const OptionRow& row : option_table()) {
      add(row, row.long_name());
      if (!row.alias.empty()) {
        add(row, std::string(row.alias));
      }
    }
  }

  // The setting on `line` (a key = value line); throws CLI::ConfigError for a key CLI11 refuses.
  std::optional<LineSetting> read(const std::string& line) {
    app_.clear();
    std::istringstream input(line);
    app_.parse_from_stream(input);
    for (const auto& [option, row] : options_) {
      if (option->count() > 0) {
        return LineSetting{row, option->results()};
      }
    }
    return std::nullopt;
  }

 private:
  void add(const OptionRow& row, const std::string& name) {
    CLI::Option* option = app_.add_option(name)
                              ->expected(1, CLI::detail::expected_max_vector_size)
                              ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
                              ->configurable(row.config_key);
    options_.emplace_back(option, &row);
  }

  CLI::App app_;
  std::vector<std::pair<CLI::Option*, const OptionRow*>> options_;
};

// What is wrong with the shape of a `key = value` line (its key, in `key`), or empty. CLI11
// would read a line without '=' as a flag set to true, and cut a string at a '#'.
std::string shape_problem(std::string_view content, std::string& key) {
  if (content.front() == '[') {
    return "sections ([...]) are not used; write every key = value at the top level";
  }
  const auto equals = content.find('=');
  if (equals == std::string_view::npos) {
    return "expected key = value, got " + in_quotes(content);
  }
  std::string_view name = trimmed(content.substr(0, equals));
  if (name.size() >= 2 && is_quote(name.front()) && name.back() == name.front()) {
    name = name.substr(1, name.size() - 2);
  }
  key = name;
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  // A letter first: CLI11 would take "--radius" for radius.
  const bool plain = !name.empty() && letter(name.front()) &&
                     std::all_of(name.begin(), name.end(), [&letter](char c) {
                       return letter(c) || (c >= '0' && c <= '9') || c == '-' || c == '_';
                     });
  if (!plain) {
    return "expected key = value, got " + in_quotes(content) +
           " (keys are option names without the dashes)";
  }
  std::string_view value = content.substr(equals + 1);
  value = trimmed(value.substr(0, value.find('#')));
  if (value.empty()) {
    return in_quotes(key) + " has no value";
  }
  if (value.front() == '[' && value.back() != ']') {
    return "the array for " + in_quotes(key) + " must end on its line, with ']'";
  }
  if (is_quote(value.front()) && (value.size() < 2 || value.back() != value.front())) {
    return "the string for " + in_quotes(key) +
           " is not closed on its line (a '#' starts a comment, even within quotes)";
  }
  return {};
}

std::string refused_key(const std::string& key) {
  const std::string name = "--" + key;
  const OptionRow* row = find_option(name);
  if (row == nullptr || (row->long_name() != name && row->alias != name)) {
    std::vector<std::string> keys;
    for (const OptionRow& option : option_table()) {
      if (option.config_key) {
        keys.push_back(option.key());
      }
    }
    const std::string nearest = nearest_name(key, keys);
    return "unknown key " + in_quotes(key) +
           (nearest.empty() ? "" : "; did you mean " + nearest + "?") +
           " (donut-tui --print-config lists the keys)";
  }
  return in_quotes(key) + " cannot be set in a config file; give " + row->long_name() +
         " on the command line";
}

}  // namespace

std::optional<std::filesystem::path> default_config_path(const OptionEnvironment& environment) {
  const std::filesystem::path config_home = environment.xdg_config_home;
  if (!config_home.empty() && config_home.is_absolute()) {
    return config_home / "donut-tui" / "config.toml";
  }
  if (!environment.home.empty()) {
    return std::filesystem::path(environment.home) / ".config" / "donut-tui" / "config.toml";
  }
  return std::nullopt;
}

std::string config_location(const std::string& source, std::size_t line) {
  return "config file " + in_quotes(source) + ", line " + std::to_string(line) + ": ";
}

std::vector<ConfigValue> parse_config(std::string_view text, const std::string& source) {
  ConfigReader reader;
  std::vector<ConfigValue> values;
  std::map<const OptionRow*, std::size_t> first_line;
  std::size_t line_number = 0;
  for (const std::string_view line : text_lines(text)) {
    ++line_number;
    const std::string_view content = trimmed(line);
    if (content.empty() || content.front() == '#') {
      continue;
    }
    const std::string at = config_location(source, line_number);
    std::string key;
    if (const std::string problem = shape_problem(content, key); !problem.empty()) {
      throw InputError(at + problem);
    }
    std::optional<LineSetting> setting;
    try {
      setting = reader.read(std::string(content));
    } catch (const CLI::ConfigError&) {
      throw InputError(at + refused_key(key));
    } catch (const CLI::Error& error) {
      throw InputError(at + error.what());
    }
    if (!setting) {
      throw InputError(at + in_quotes(key) + " has no value");
    }
    const OptionRow& row = *setting->row;
    if (const auto seen = first_line.find(&row); seen != first_line.end()) {
      throw InputError(at + in_quotes(key) + " is set twice (first on line " +
                       std::to_string(seen->second) + "); keep one");
    }
    first_line.emplace(&row, line_number);
    std::string joined;
    if (row.kind == ValueKind::Numbers) {
      for (const std::string& value : setting->values) {
        joined += (joined.empty() ? "" : ",") + value;
      }
    } else if (setting->values.size() != 1) {
      throw InputError(at + in_quotes(key) + " takes one value, got " +
                       std::to_string(setting->values.size()) + "; put a text in quotes");
    } else {
      joined = setting->values.front();
    }
    values.push_back({&row, std::move(joined), line_number});
  }
  return values;
}

std::optional<std::vector<ConfigValue>> read_config_file(const std::filesystem::path& path,
                                                         bool required) {
  std::error_code error;
  if (!required && !std::filesystem::exists(std::filesystem::symlink_status(path, error))) {
    return std::nullopt;
  }
  return parse_config(read_small_file(path, kMaxConfigFileBytes, "config file"), path.string());
}

std::string config_line(const OptionRow& row, const std::string& text, const std::string& label) {
  std::string canonical = text;
  std::string written;
  if (row.kind == ValueKind::Number) {
    canonical = number_text(parse_number(text, label));
    written = canonical;
  } else if (row.kind == ValueKind::Numbers && text.find(',') != std::string::npos) {
    canonical.clear();
    for (const double value : parse_numbers(text, 3, label)) {
      canonical += (canonical.empty() ? "" : ",") + number_text(value);
      written += (written.empty() ? "[" : ", ") + number_text(value);
    }
    written += "]";
  } else if (row.kind == ValueKind::Flag) {
    written = canonical;
  } else {
    const char quote = text.find_first_of("\"\\") == std::string::npos ? '"' : '\'';
    written = quote + text + quote;
  }
  std::string line = row.key() + " = " + written;
  bool reads_back = false;
  try {
    const auto values = parse_config(line, "");
    reads_back =
        values.size() == 1 && values.front().row == &row && values.front().text == canonical;
  } catch (const InputError&) {
    reads_back = false;
  }
  if (!reads_back) {
    throw InputError(label + " " + in_quotes(text) +
                     " cannot be written in a config file (a '#', both kinds of quote or a "
                     "control character in it)");
  }
  return line;
}

}  // namespace donut
