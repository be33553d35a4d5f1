// SPDX-License-Identifier: MIT
#include "donut/math/angles.hpp"

#include <cmath>

namespace donut {

double wrap_angle(double radians) {
  double wrapped = std::fmod(radians, kTwoPi);
  if (wrapped < 0.0) {
    wrapped += kTwoPi;
  }
  // fmod of a tiny negative number plus 2pi rounds up to 2pi itself.
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

EulerAngles wrapped(const EulerAngles& angles) {
  return {wrap_angle(angles.alpha), wrap_angle(angles.beta), wrap_angle(angles.gamma)};
}

EulerAngles advanced(const EulerAngles& angles, const AngularRates& rates, double seconds) {
  return wrapped({angles.alpha + rates.alpha * seconds, angles.beta + rates.beta * seconds,
                  angles.gamma + rates.gamma * seconds});
}

}  // namespace donut
