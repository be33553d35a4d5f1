// SPDX-License-Identifier: MIT
#include "donut/scene/speed.hpp"

#include <algorithm>
#include <cmath>

namespace donut {

double speed_factor(int speed) {
  const int steps = std::clamp(speed, kMinSpeed, kMaxSpeed) - kDefaultSpeed;
  return std::exp2(0.5 * steps);  // 2^0 is exactly 1: the default changes nothing
}

}  // namespace donut
