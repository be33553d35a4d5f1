// SPDX-License-Identifier: MIT
// The value parsers of options.hpp: a number, a whole number, numbers joined by commas, WxH.
#include "donut/options/options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

namespace donut {
namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (;;) {
    const auto at = text.find(separator);
    parts.push_back(text.substr(0, at));
    if (at == std::string_view::npos) {
      return parts;
    }
    text.remove_prefix(at + 1);
  }
}

}  // namespace

double parse_number(std::string_view text, const std::string& option) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error == std::errc::result_out_of_range && stop == end) {
    // strtod tells the two apart: huge comes back as infinity, tiny as (nearly) zero.
    const bool huge = std::isinf(std::strtod(std::string(text).c_str(), nullptr));
    throw InputError(option + " " + in_quotes(text) +
                     (huge ? " is beyond what a double holds" : " is too close to 0 for a double"));
  }
  if (text.empty() || error != std::errc() || stop != end) {
    throw InputError(option + " expects a number, got " + in_quotes(text));
  }
  if (!std::isfinite(value)) {
    throw InputError(option + " expects a finite number, got " + in_quotes(text));
  }
  return value;
}

int parse_integer(std::string_view text, const std::string& option) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error == std::errc::result_out_of_range) {
    throw InputError(option + " " + in_quotes(text) + " is far too large");
  }
  if (text.empty() || error != std::errc() || stop != end) {
    throw InputError(option + " expects a whole number, got " + in_quotes(text));
  }
  return value;
}

std::vector<double> parse_numbers(std::string_view text, std::size_t count,
                                  const std::string& option) {
  const auto parts = split(text, ',');
  if (parts.size() != count) {
    throw InputError(option + " expects " + std::to_string(count) +
                     " comma-separated numbers like 1,0.5,0, got " + in_quotes(text));
  }
  std::vector<double> values;
  values.reserve(count);
  for (std::string_view part : parts) {
    values.push_back(parse_number(part, option));
  }
  return values;
}

std::pair<int, int> parse_dimensions(std::string_view text, const std::string& option,
                                     std::string_view example) {
  std::string lower(text);
  std::replace(lower.begin(), lower.end(), 'X', 'x');
  const auto parts = split(lower, 'x');
  if (parts.size() != 2) {
    throw InputError(option + " expects two whole numbers like " + std::string(example) + ", got " +
                     in_quotes(text));
  }
  return {parse_integer(parts[0], option), parse_integer(parts[1], option)};
}

}  // namespace donut
