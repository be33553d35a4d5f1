// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace donut::fuzz {

inline constexpr std::size_t kMaxArguments = 64;

// A command line from fuzz input: "donut-tui" then one argument per line. Arguments never hold
// a newline, so a one-line message stays checkable.
inline std::vector<std::string> arguments_from(std::string_view text) {
  std::vector<std::string> args{"donut-tui"};
  while (!text.empty() && args.size() <= kMaxArguments) {
    const auto end = text.find('\n');
    args.emplace_back(text.substr(0, end));
    if (end == std::string_view::npos) {
      break;
    }
    text.remove_prefix(end + 1);
  }
  return args;
}

}  // namespace donut::fuzz
