// SPDX-License-Identifier: MIT
// donut-tui-docs: writes the man page and the bash completion from the option, key and mode
// tables, so that neither can drift from the program. The build runs it; it is not installed.
//   donut-tui-docs man TEMPLATE EXAMPLE_CONFIG OUTPUT [DATADIR]
//     (DATADIR: the data directory the page is installed with, when not the configured one)
//   donut-tui-docs completion OUTPUT

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "donut/frame/mode_drawing.hpp"
#include "donut/input/keys.hpp"
#include "donut/install_paths.hpp"
#include "donut/options/option_table.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut/version.hpp"

namespace {

using donut::OptionRow;

// Text as roff shows it: backslashes and dashes escaped.
std::string roff(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
  }
  return out;
}

// A line of text, which must not start like a request.
std::string roff_line(const std::string& text) {
  return (!text.empty() && (text.front() == '.' || text.front() == '\'') ? "\\&" : "") + text +
         "\n";
}

std::string bold(std::string_view text) {
  return "\\fB" + roff(text) + "\\fR";
}

std::string italic(std::string_view text) {
  return "\\fI" + roff(text) + "\\fR";
}

// ".TP" entries, one per option: its spellings and value, then what it does, the values it
// takes, its default, the runs it goes with and its config key.
std::string man_options() {
  std::string out;
  for (const OptionRow& row : donut::option_table()) {
    std::string tag;
    for (const std::string& spelling : row.spellings()) {
      tag += tag.empty() ? "" : ", ";
      tag += bold(spelling);
      if (!row.value_name.empty() && spelling.rfind("--", 0) == 0) {
        tag += ' ';
        tag += italic(row.value_name);
      }
    }
    std::string body = roff(row.details.empty() ? row.summary : row.details) + ".";
    if (!row.range().empty()) {
      body += " Values: " + roff(row.range()) + ".";
    }
    if (!row.default_value.empty()) {
      body += " Default: " + bold(row.default_value) + ".";
    } else if (!row.unset.empty()) {
      body += " Without it: " + roff(row.unset) + ".";
    }
    if (row.selects == 0) {
      body += " Goes with " + roff(donut::run_names(row.runs)) + ".";
    }
    if (row.config_key) {
      body += " Config key: " + bold(row.key()) + ".";
    }
    out += ".TP\n" + roff_line(tag) + roff_line(body);
  }
  return out;
}

std::string man_keys() {
  std::string out;
  for (const donut::KeyCommand& command : donut::key_table()) {
    out += ".TP\n" + roff_line(bold(command.keys)) + roff_line(roff(command.description));
  }
  return out;
}

std::string man_modes() {
  std::string out;
  for (const donut::ModeSpec& mode : donut::render_modes()) {
    out += ".TP\n" + roff_line(bold(mode.name)) +
           roff_line(std::to_string(mode.pixels_wide) + "x" + std::to_string(mode.pixels_tall) +
                     " pixels a cell (wide x tall), drawn with " +
                     roff(donut::mode_drawing(mode.mode).glyphs) +
                     (mode.needs_unicode ? "; needs UTF\\-8." : "."));
  }
  return out;
}

std::string man_config_keys() {
  std::string keys;
  for (const OptionRow& row : donut::option_table()) {
    if (row.config_key) {
      keys += (keys.empty() ? "" : ", ") + bold(row.key());
      if (!row.alias.empty()) {
        keys += " (or " + bold(row.alias.substr(2)) + ")";
      }
    }
  }
  return roff_line(keys + ".");
}

// Thrown for a file that cannot be read.
struct Unreadable {
  std::string path;
};

std::ifstream opened(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    throw Unreadable{path};
  }
  return file;
}

std::string man_example(const std::string& path) {
  std::ifstream file = opened(path);
  std::string out;
  for (std::string line; std::getline(file, line);) {
    out += roff_line(roff(line));
  }
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// A path in roff, with a place to break the line after each / (\:), so that a long prefix
// (cmake --install --prefix /a/deep/build/tree) still fits the page: groff -ww warns otherwise.
std::string roff_path(const std::string& path) {
  return replaced(roff(path), "/", "/\\:");
}

// The page from its template, for the ramps installed in `data_dir`. The template's own notes
// are left out: its comments before .TH (about the template) and the lines between two
// `.\" @TEMPLATE@` comments (what man -l shows of the template).
std::string man_page(const std::string& template_path, const std::string& example_path,
                     const std::string& data_dir) {
  std::ifstream file = opened(template_path);
  std::string out =
      ".\\\" The man page of donut-tui, written by donut-tui-docs from doc/donut-tui.1.in.\n";
  bool head = true;
  bool template_note = false;
  for (std::string line; std::getline(file, line);) {
    head = head && !line.starts_with(".TH ");
    if (head && line.starts_with(".\\\"")) {
      continue;
    }
    if (line.starts_with(".\\\" @TEMPLATE@")) {
      template_note = !template_note;
    } else if (template_note) {
      continue;
    } else if (line == "@OPTIONS@") {
      out += man_options();
    } else if (line == "@KEYS@") {
      out += man_keys();
    } else if (line == "@MODES@") {
      out += man_modes();
    } else if (line == "@CONFIG_KEYS@") {
      out += man_config_keys();
    } else if (line == "@EXAMPLE_CONFIG@") {
      out += man_example(example_path);
    } else {
      line = replaced(line, "@VERSION@", std::string(donut::kVersion));
      line = replaced(line, "@BUILT_DATADIR@", roff_path(donut::kInstalledDataDir));
      out += replaced(line, "@DATADIR@", roff_path(data_dir)) + "\n";
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& words, std::string_view separator) {
  std::string text;
  for (const std::string& word : words) {
    text += (text.empty() ? "" : std::string(separator)) + word;
  }
  return text;
}

// The bash completion: option names, and for each value what bash can offer.
std::string completion() {
  std::vector<std::string> names, files, nothing;
  std::string cases;
  for (const OptionRow& row : donut::option_table()) {
    const auto spellings = row.spellings();
    names.insert(names.end(), spellings.begin(), spellings.end());
    if (row.value_name.empty()) {
      continue;
    }
    const std::string pattern = joined(spellings, "|");
    switch (row.completion) {
      case donut::Completion::Choices:
        cases += "    " + pattern + ")\n        COMPREPLY=($(compgen -W '" +
                 joined(row.choices, " ") + "' -- \"$cur\"))\n        return\n        ;;\n";
        break;
      case donut::Completion::Ramps:
        cases += "    " + pattern +
                 ")\n"
                 "        # The ramps' names (first in each line of --list-ramps), and ramp files\n"
                 "        COMPREPLY=($(compgen -W \"$(\"${words[0]}\" --list-ramps 2>/dev/null |\n"
                 "            cut -d' ' -f1)\" -- \"$cur\"))\n"
                 "        _filedir ramp\n        return\n        ;;\n";
        break;
      case donut::Completion::Files:
        files.insert(files.end(), spellings.begin(), spellings.end());
        break;
      case donut::Completion::None:
        nothing.insert(nothing.end(), spellings.begin(), spellings.end());
        break;
    }
  }
  if (!files.empty()) {
    cases += "    " + joined(files, "|") + ")\n        _filedir\n        return\n        ;;\n";
  }
  if (!nothing.empty()) {
    cases +=
        "    " + joined(nothing, "|") +
        ")\n        # a number, a list or a size: nothing to offer\n        return\n        ;;\n";
  }
  return "# bash completion for donut-tui, written by donut-tui-docs from donut-tui's option "
         "table\n"
         "# (src/options/option_table.cpp); do not edit.\n"
         "_donut_tui() {\n"
         "    local cur prev words cword split\n"
         "    _init_completion -s || return\n"
         "    case $prev in\n" +
         cases +
         "    esac\n"
         "    $split && return\n"
         "    if [[ $cur == -* ]]; then\n"
         "        COMPREPLY=($(compgen -W '" +
         joined(names, " ") +
         "' -- \"$cur\"))\n"
         "    fi\n"
         "} &&\n"
         "    complete -F _donut_tui donut-tui\n";
}

bool write(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) {
    std::cerr << "donut-tui-docs: cannot write " << path << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  if ((args.size() == 5 || args.size() == 6) && args[1] == "man") {
    try {
      const std::string data_dir = args.size() == 6 ? args[5] : donut::kInstalledDataDir;
      return write(args[4], man_page(args[2], args[3], data_dir)) ? 0 : 1;
    } catch (const Unreadable& file) {
      std::cerr << "donut-tui-docs: cannot read " << file.path << "\n";
      return 1;
    }
  }
  if (args.size() == 3 && args[1] == "completion") {
    return write(args[2], completion()) ? 0 : 1;
  }
  std::cerr << "usage: donut-tui-docs man TEMPLATE EXAMPLE_CONFIG OUTPUT [DATADIR] | "
               "completion OUTPUT\n";
  return 2;
}
