// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "donut/options/option_table.hpp"
#include "donut/options/options.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

// The option table's building blocks: the factories that make a row's value (its kind, bounds,
// default and reader) from the field it fills, and the checks their readers share.
namespace donut::option_rows {

inline std::string range_text(const Bounds& bounds) {
  return number_text(bounds.low) + " to " + number_text(bounds.high);
}

// "a, b or c"
inline std::string either(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return text;
}

// "a, b, c", as the messages about a name list them.
inline std::string comma_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

inline void require_range(double value, const Bounds& bounds, const std::string& option,
                          std::string_view text) {
  if (value < bounds.low || value > bounds.high) {
    throw InputError(option + " " + std::string(text) + " is out of range; use " +
                     range_text(bounds));
  }
}

inline bool read_flag(const std::string& text, const std::string& label) {
  if (text != "true" && text != "false") {
    throw InputError(label + " expects true or false, got " + in_quotes(text));
  }
  return text == "true";
}

inline std::string read_file_name(const std::string& text, const std::string& label) {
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
// The field's default, as Options{} has it.
template <class Member>
auto default_of(Member member) {
  Options defaults;
  return field(defaults, member);
}

template <class T>
struct IsOptional : std::false_type {
  using Value = T;
};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {
  using Value = T;
};

// A name from `row.choices`, at its index `found`; else the message for an unknown one.
inline std::size_t read_choice(const OptionRow& row, const std::string& text,
                               const std::string& label, std::size_t found) {
  if (found >= row.choices.size()) {
    const std::string use =
        row.choices.size() == 2 ? either(row.choices) : "one of " + comma_list(row.choices);
    throw InputError(label + " " + in_quotes(text) + " is unknown; use " + use);
  }
  return found;
}

inline std::size_t index_of(const std::vector<std::string>& names, std::string_view text) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), text) - names.begin());
}

// The row factories: each makes a row's value (its kind, bounds, default and reader) from the
// field it fills, and `row` brings the rest (names, help, runs).

// One number within `bounds` (a whole one for a whole field); the default is the field's.
template <class Member>
OptionRow number_into(Member member, Bounds bounds, OptionRow row) {
  using Field = std::decay_t<decltype(default_of(member))>;
  row.kind = ValueKind::Number;
  row.bounds = bounds;
  if constexpr (!IsOptional<Field>::value) {
    if (row.unset.empty()) {
      row.default_value = number_text(static_cast<double>(default_of(member)));
    }
  }
  row.read = [member](const OptionRow& self, const std::string& text, const std::string& label,
                      Options& options) {
    if constexpr (std::is_floating_point_v<typename IsOptional<Field>::Value>) {
      field(options, member) = self.number(text, label);
    } else {
      field(options, member) = self.integer(text, label);
    }
  };
  return row;
}

// Three numbers, each within `bounds` where there are any, made into the field by `make`.
template <class T, class Make>
OptionRow triple_into(T DonutState::*member, std::optional<Bounds> bounds, Make make,
                      OptionRow row) {
  const T start = default_of(member);
  row.kind = ValueKind::Numbers;
  row.bounds = bounds;
  row.default_value =
      number_text(start.alpha) + "," + number_text(start.beta) + "," + number_text(start.gamma);
  row.read = [member, make](const OptionRow& self, const std::string& text,
                            const std::string& label, Options& options) {
    const auto values = self.numbers(text, 3, label);
    field(options, member) = make(T{values[0], values[1], values[2]});
  };
  return row;
}

// A flag, or (`on` false) its opposite, for a --no- option.
template <class Member>
OptionRow flag_into(Member member, OptionRow row, bool on = true) {
  row.kind = ValueKind::Flag;
  row.read = [member, on](const OptionRow&, const std::string& text, const std::string& label,
                          Options& options) {
    field(options, member) = read_flag(text, label) == on;
  };
  return row;
}
template <class Member>
OptionRow flag_off_into(Member member, OptionRow row) {
  return flag_into(member, std::move(row), false);
}

// On or off into an optional switch, which left empty lets the program decide (say how in
// row.unset).
inline OptionRow on_off_into(std::optional<bool> DonutState::*member, OptionRow row) {
  row.kind = ValueKind::Text;
  row.completion = Completion::Choices;
  row.choices = {"on", "off"};
  row.read = [member](const OptionRow& self, const std::string& text, const std::string& label,
                      Options& options) {
    field(options, member) = read_choice(self, text, label, index_of(self.choices, text)) == 0;
  };
  return row;
}

// A file's name.
inline OptionRow file_name_into(std::string Options::*member, OptionRow row) {
  row.kind = ValueKind::Text;
  row.value_name = "FILE";
  row.completion = Completion::Files;
  row.read = [member](const OptionRow&, const std::string& text, const std::string& label,
                      Options& options) {
    if (member != nullptr) {
      field(options, member) = read_file_name(text, label);
    } else {
      read_file_name(text, label);
    }
  };
  return row;
}

// One of `names` (the table that owns them gives them, in its order), into the field as its
// index (the default is the field's, unless row.unset says what happens without it); `find` looks a
// name up where the table knows more spellings, and `origin`, where set, keeps where the value came
// from.
template <class Member>
OptionRow choice_into(Member member, std::vector<std::string> names, OptionRow row,
                      std::size_t (*find)(std::string_view) = nullptr,
                      std::string Options::*origin = nullptr) {
  using Field = std::decay_t<decltype(default_of(member))>;
  row.kind = ValueKind::Text;
  row.completion = Completion::Choices;
  if (row.unset.empty()) {
    row.default_value = names.at(static_cast<std::size_t>(default_of(member)));
  }
  row.choices = std::move(names);
  row.read = [member, find, origin](const OptionRow& self, const std::string& text,
                                    const std::string& label, Options& options) {
    const std::size_t found = find != nullptr ? find(text) : index_of(self.choices, text);
    field(options, member) = static_cast<Field>(read_choice(self, text, label, found));
    if (origin != nullptr) {
      options.*origin = label;
    }
  };
  return row;
}

// A mode option: it asks for `run` and goes with it alone.
inline OptionRow selecting(Run run, OptionRow row) {
  row.runs = run;
  row.selects = run;
  return row;
}

template <class Table, class Name>
std::vector<std::string> names_of(const Table& table, Name name) {
  std::vector<std::string> names;
  names.reserve(std::size(table));
  for (const auto& entry : table) {
    names.emplace_back(entry.*name);
  }
  return names;
}

}  // namespace donut::option_rows
