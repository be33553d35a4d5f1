// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string_view>

namespace donut {

// An option's sentence in the man page (and the README), where it says more than the summary
// --help gives. Kept apart from the option table so that its rows stay short.
struct OptionDetails {
  std::string_view name;  // the long name: "--radius"
  std::string_view text;
};

// All of them, in --help's order; option_table() gives each row its own.
std::span<const OptionDetails> option_details();
// The sentence of the option with this long name, or empty: the man page uses the summary.
std::string_view option_details(std::string_view long_name);

}  // namespace donut
