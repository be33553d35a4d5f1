// SPDX-License-Identifier: MIT
#pragma once

namespace donut {

// One speed for every rate, as cmatrix's digits: 1 to 9, each step sqrt(2) times the one before,
// so that 1 is a quarter, 3 half, 5 as the rates say (exactly: times 1), 7 twice and 9 four
// times as fast.
inline constexpr int kMinSpeed = 1;
inline constexpr int kDefaultSpeed = 5;
inline constexpr int kMaxSpeed = 9;

// What the rates are multiplied by at `speed` (within kMinSpeed to kMaxSpeed).
double speed_factor(int speed);

}  // namespace donut
