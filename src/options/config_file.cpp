// SPDX-License-Identifier: MIT
#include "donut/options/config_file.hpp"

#include <sys/stat.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <map>
#include <utility>

#include "donut/files/text_file.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/text/utf8.hpp"

namespace donut {
namespace {

std::string refused_key(const std::string& key) {
  const std::string name = "--" + key;
  const OptionRow* row = find_option(name);
  if (row != nullptr && (row->long_name() == name || row->alias == name)) {
    return in_quotes(key) + " cannot be set in a config file; give " + row->long_name() +
           " on the command line";
  }
  const std::size_t dashes = std::min(key.find_first_not_of('-'), key.size());
  if (const OptionRow* undashed = find_config_key(key.substr(dashes));
      dashes > 0 && undashed != nullptr) {
    return "unknown key " + in_quotes(key) +
           "; keys are option names without the dashes: " + undashed->key();
  }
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

// The line (from 1) of the first carriage return that no line feed follows, or 0. TOML ends a
// line with LF or CR LF only; toml++ would say "expected '\n' after '\r'" without saying why.
std::size_t lone_carriage_return(std::string_view text) {
  for (std::size_t at = text.find('\r'); at != std::string_view::npos;
       at = text.find('\r', at + 1)) {
    if (at + 1 == text.size() || text[at + 1] != '\n') {
      return static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n')) + 1;
    }
  }
  return 0;
}

// What toml++ says is wrong, in the project's words: the problem, and what to do. The first
// whose text toml++'s holds is taken, so the narrower come first.
struct Rewording {
  std::string_view says;  // part of toml++'s description
  std::string_view problem;
  std::string_view fix;
};
constexpr Rewording kRewordings[] = {
    {"nested value depth", "arrays nested too deep",
     "no key takes more than one array of numbers: rates = [1, 0.5, 0]"},
    {"length limit", "a value too long", "no key takes one that long"},
    {"maximum length", "a value too long", "no key takes one that long"},
    {"too long", "a number too long", "write it with fewer digits"},
    {"maximum precision", "a number with too many decimals", "write it with fewer"},
    {"into existing inline table", "a key added to an inline table ({...}) after it",
     "write every key = value at the top level"},
    {"redefine", "a key set twice", "keep one"},
    {"could not determine value type", "a value of no kind TOML knows",
     "a text goes in quotes (ramp = \"my ramp\"), a flag is true or false"},
    {"control character", "a string not ended on its line, or a control character in it",
     "end a string on its line, and write a control character in it as \\u001B"},
    {"utf-8", "text that is not UTF-8", "save the file as UTF-8"},
    {"U+", "a \\u escape that names no character",
     "name one from U+0000 to U+10FFFF, no surrogate"},
    {"escape sequence", "an escape no TOML string has",
     "write a backslash as \\\\, or put the text in 'single quotes'"},
    {"end-of-file", "the file ends inside a value", "close its quotes or brackets"},
    {"underscore", "an underscore out of place in a number", "put one only between digits"},
    {"leading zero", "a number with a leading zero", "write 7, not 07"},
    {"blank bare key", "a table with an empty name", "write every key = value at the top level"},
    {"expected '='", "a key without = and a value after it", "write key = value"},
    {"expected value,", "a key with no value after its =", "write key = value"},
    {"year", "a date that is not one", "no key takes a date: a text goes in quotes"},
    {"month", "a date that is not one", "no key takes a date: a text goes in quotes"},
    {"day", "a date that is not one", "no key takes a date: a text goes in quotes"},
    {"hour", "a time that is not one", "no key takes a time: a text goes in quotes"},
    {"minute", "a time that is not one", "no key takes a time: a text goes in quotes"},
    {"second", "a time that is not one", "no key takes a time: a text goes in quotes"},
    {"'}'", "an inline table ({...}) not closed as TOML closes one",
     "write every key = value at the top level"},
    {"']'", "an array not closed as TOML closes one", "write it as [1, 0.5, 0]"},
    {"digit", "a number that is not one", "write numbers as 2, 0.5 or -1e3"},
    {"exponent", "a number that is not one", "write numbers as 2, 0.5 or -1e3"},
    {"keys, tables", "a line that is not key = value",
     "a key is letters, digits, - and _, or text in quotes"},
    {"bare key", "a key that is not one", "a key is letters, digits, - and _, or text in quotes"},
    {"value-terminator", "more after the value on its line",
     "one key = value a line; a comment starts with #"},
    {"comment or whitespace", "more after the value on its line",
     "one key = value a line; a comment starts with #"},
};

// toml++'s description ("Error while parsing key-value pair: expected '=', saw '3'") as the rest
// of one line in the project's words: what is wrong (and what toml++ found there), and what to
// do. Nothing of toml++'s own wording, which names its parser's workings.
std::string syntax_problem(const toml::parse_error& error) {
  const std::string_view description = error.description();
  std::string found;
  if (const std::size_t saw = description.rfind("saw '"); saw != std::string_view::npos) {
    found = " (found " + std::string(description.substr(saw + 4)) + ")";
  }
  for (const Rewording& rewording : kRewordings) {
    if (description.find(rewording.says) != std::string_view::npos) {
      return std::string(rewording.problem) + found + "; " + std::string(rewording.fix);
    }
  }
  return "a line that TOML cannot read" + found +
         "; the file is TOML: key = value lines, a text in quotes (donut-tui --print-config "
         "writes one)";
}

// What a TOML value is, for messages about one of the wrong type.
std::string described(const toml::node& node) {
  if (const auto* text = node.as_string()) {
    return "the string " + in_quotes(text->get());
  }
  if (const auto* number = node.as_integer()) {
    return "the number " + std::to_string(number->get());
  }
  if (const auto* number = node.as_floating_point()) {
    return "the number " + number_text(number->get());
  }
  if (const auto* flag = node.as_boolean()) {
    return flag->get() ? "true" : "false";
  }
  return node.is_array() ? "an array" : node.is_table() ? "a table" : "a date or time";
}

std::optional<std::string> number_of(const toml::node& node) {
  if (const auto* number = node.as_integer()) {
    return std::to_string(number->get());
  }
  if (const auto* number = node.as_floating_point()) {
    return number_text(number->get());
  }
  return std::nullopt;
}

// The value as the option takes it on the command line; `label` ("config file 'F', line 2:
// radius") names it when it is of a type the option does not take.
std::string option_text(const OptionRow& row, const toml::node& node, const std::string& label) {
  const auto wrong = [&](const std::string& expected) {
    return InputError(label + " expects " + expected + ", got " + described(node));
  };
  if (row.kind == ValueKind::Flag) {
    if (const auto* flag = node.as_boolean()) {
      return flag->get() ? "true" : "false";
    }
    throw wrong("true or false");
  }
  if (row.kind == ValueKind::Number || row.kind == ValueKind::Numbers) {
    if (auto number = number_of(node)) {
      return *number;
    }
  }
  if (row.kind == ValueKind::Numbers) {
    if (const auto* array = node.as_array()) {
      std::string joined;
      for (const toml::node& item : *array) {
        const auto number = number_of(item);
        if (!number) {
          throw InputError(label + " expects numbers in its array, like [1, 0.5, 0], got " +
                           described(item));
        }
        joined += (joined.empty() ? "" : ",") + *number;
      }
      return joined;
    }
  }
  if (row.kind == ValueKind::Number) {
    throw wrong("a number");
  }
  if (row.kind == ValueKind::Texts && node.is_array()) {
    std::string joined;
    for (const toml::node& item : *node.as_array()) {
      const auto* text = item.as_string();
      if (text == nullptr || text->get().find(',') != std::string::npos) {
        throw InputError(label + " expects texts in quotes in its array, like [\"#201000\", " +
                         "\"#ffffe0\"], got " + described(item));
      }
      joined += (joined.empty() ? "" : ",") + text->get();
    }
    return joined;
  }
  const auto* text = node.as_string();
  if (text == nullptr) {
    throw wrong(row.kind == ValueKind::Numbers ? "an array of numbers or a name in quotes"
                                               : "a text in quotes");
  }
  if (text->get().find('\0') != std::string::npos) {
    throw InputError(label + " " + in_quotes(text->get()) + " has a NUL character; remove it");
  }
  return text->get();
}

// A key of the file and the line it is on.
struct Entry {
  std::string key;
  std::size_t line = 0;
  const toml::node* node = nullptr;
};

// `text` as a TOML basic string ("..."), or nothing when it is not UTF-8, which TOML cannot hold.
std::optional<std::string> basic_string(std::string_view text) {
  std::string written = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const Utf8Character character = utf8_character_at(text, i);
    if (character.length == 0) {
      return std::nullopt;
    }
    const char32_t code = character.code_point;
    if (code == '"' || code == '\\') {
      written += '\\';
      written += static_cast<char>(code);
    } else if (is_control(code)) {
      constexpr std::string_view kHex = "0123456789ABCDEF";
      written += "\\u00";
      written += kHex[(code >> 4U) & 0xFU];
      written += kHex[code & 0xFU];
    } else {
      written += text.substr(i, character.length);
    }
    i += character.length;
  }
  return written + '"';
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
  if (const std::size_t line = lone_carriage_return(text); line != 0) {
    throw InputError(config_location(source, line) +
                     "a carriage return without a line feed after it; TOML lines end in LF or "
                     "CR LF (tr '\\r' '\\n' converts a file from old Mac line ends)");
  }
  toml::table table;
  try {
    table = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& error) {
    throw InputError(config_location(source, error.source().begin.line) + syntax_problem(error));
  }
  std::vector<Entry> entries;
  for (const auto& [key, node] : table) {
    entries.push_back({std::string(key.str()), key.source().begin.line, &node});
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.line < b.line; });
  std::vector<ConfigValue> values;
  std::map<const OptionRow*, std::size_t> first_line;
  for (const Entry& entry : entries) {
    const std::string at = config_location(source, entry.line);
    if (const toml::table* inline_table = entry.node->as_table();
        inline_table != nullptr && inline_table->is_inline()) {
      throw InputError(at + in_quotes(entry.key) +
                       " is an inline table ({...}), which no key takes; write every key = "
                       "value at the top level");
    }
    if (entry.node->is_table()) {
      throw InputError(at +
                       "sections ([...]) and dotted keys are not used; write every key = value "
                       "at the top level");
    }
    const OptionRow* row = find_config_key(entry.key);
    if (row == nullptr) {
      throw InputError(at + refused_key(entry.key));
    }
    if (const auto seen = first_line.find(row); seen != first_line.end()) {
      throw InputError(at + in_quotes(entry.key) + " is set twice (first on line " +
                       std::to_string(seen->second) + "); keep one");
    }
    first_line.emplace(row, entry.line);
    values.push_back({row, option_text(*row, *entry.node, at + row->key()), entry.line});
  }
  return values;
}

bool names_no_file(int error) {
  return error == ENOENT || error == ENOTDIR;
}

std::optional<std::vector<ConfigValue>> read_config_file(const std::filesystem::path& path,
                                                         bool required) {
  // Only a file that is not there is no error for the default one: one that cannot be looked at
  // (a directory on the way that may not be searched, a loop of links) is reported as --config's.
  struct stat status {};
  if (!required && ::lstat(path.c_str(), &status) != 0 && names_no_file(errno)) {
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
      const std::string number = number_text(value);
      canonical += (canonical.empty() ? "" : ",") + number;
      written += written.empty() ? "[" : ", ";
      written += number;
    }
    written += "]";
  } else if (row.kind == ValueKind::Flag) {
    written = canonical;
  } else if (row.kind == ValueKind::Texts) {
    for (std::size_t start = 0; start <= text.size();) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      const auto quoted = basic_string(text.substr(start, comma - start));
      if (!quoted) {
        throw InputError(label + " " + in_quotes(text) +
                         " cannot be written in a config file: " + "it is not UTF-8");
      }
      written += (written.empty() ? "[" : ", ") + *quoted;
      start = comma + 1;
    }
    written += "]";
  } else if (const auto quoted = basic_string(text)) {
    written = *quoted;
  } else {
    throw InputError(label + " " + in_quotes(text) +
                     " cannot be written in a config file: it is not UTF-8, and a TOML file "
                     "holds only UTF-8 text");
  }
  std::string line = row.key() + " = " + written;
  const auto values = parse_config(line, "");
  if (values.size() != 1 || values.front().row != &row || values.front().text != canonical) {
    throw InputError(label + " " + in_quotes(text) + " does not read back from a config file");
  }
  return line;
}

}  // namespace donut
