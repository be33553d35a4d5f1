// SPDX-License-Identifier: MIT
#pragma once

namespace donut {

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

// Euler angles in radians: alpha about x, beta about y, gamma about z (seed section 3).
struct EulerAngles {
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;

  friend constexpr bool operator==(const EulerAngles&, const EulerAngles&) = default;
};

// Rotation rates in radians per second about x, y and z.
struct AngularRates {
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;

  friend constexpr bool operator==(const AngularRates&, const AngularRates&) = default;
};

// Maps any finite angle into [0, 2pi).
double wrap_angle(double radians);
EulerAngles wrapped(const EulerAngles& angles);

// The angles after turning at `rates` for `seconds`, wrapped.
EulerAngles advanced(const EulerAngles& angles, const AngularRates& rates, double seconds);

}  // namespace donut
