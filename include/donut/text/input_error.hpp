// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>

namespace donut {

// A problem with what the user gave us (an option, a ramp file, the environment). Its message is
// one line that names the problem and how to fix it; the program exits with kExitUsage.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitUsage = 2;

// Something the system refused while running (a limit on open files, say): not the user's
// input, not a bug either. One line naming it; the program exits with 1.
class SystemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace donut
