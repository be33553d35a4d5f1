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

}  // namespace donut
