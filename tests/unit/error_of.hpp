// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>

#include "donut/text/input_error.hpp"

namespace donut::testing {

// The message of the InputError that `action` throws, or "" when it throws none.
inline std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace donut::testing
