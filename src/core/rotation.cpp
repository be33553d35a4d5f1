#include "donut/rotation.hpp"

#include <cmath>

namespace donut {

Mat3 Mat3::transposed() const {
  Mat3 t;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      t.m[r][c] = m[c][r];
    }
  }
  return t;
}

double Mat3::determinant() const {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 p;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      p.m[r][c] = a.m[r][0] * b.m[0][c] + a.m[r][1] * b.m[1][c] + a.m[r][2] * b.m[2][c];
    }
  }
  return p;
}

Vec3d operator*(const Mat3& a, Vec3d v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

Mat3 rotation_x(double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return {{{{1, 0, 0}, {0, c, -s}, {0, s, c}}}};
}

Mat3 rotation_y(double beta) {
  const double c = std::cos(beta), s = std::sin(beta);
  return {{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}}};
}

Mat3 rotation_z(double gamma) {
  const double c = std::cos(gamma), s = std::sin(gamma);
  return {{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}};
}

Mat3 rotation_zyx(const EulerAngles& angles) {
  const double ca = std::cos(angles.alpha), sa = std::sin(angles.alpha);
  const double cb = std::cos(angles.beta), sb = std::sin(angles.beta);
  const double cg = std::cos(angles.gamma), sg = std::sin(angles.gamma);
  return {{{
      {cb * cg, sa * sb * cg - ca * sg, ca * sb * cg + sa * sg},
      {cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - sa * cg},
      {-sb, sa * cb, ca * cb},
  }}};
}

}  // namespace donut
