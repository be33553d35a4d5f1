// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>

#include "donut/math/rotation.hpp"

namespace donut {

// What the tests ask of a rotation matrix (the program never needs them): its transpose (its
// inverse, for a rotation) and its determinant (1, for a rotation).
inline Mat3 transposed(const Mat3& a) {
  Mat3 t;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      t.m[r][c] = a.m[c][r];
    }
  }
  return t;
}

inline double determinant(const Mat3& a) {
  const auto& m = a.m;
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

}  // namespace donut
