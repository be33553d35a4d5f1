// SPDX-License-Identifier: MIT
#pragma once

namespace donut {

// The samples j of a circle of `count` that may face the viewer, as up to two strips [begin, end).
struct SampleStrips {
  int begin[2] = {0, 0};
  int end[2] = {0, 0};
  int count = 0;
};

// Front-facing means a sin(phi) + b cos(phi) + c <= 0 (see facing_arcs.cpp); the strips cover every
// sample for which float rounding could still say so.
SampleStrips front_facing_strips(double a, double b, double c, int count);

// a sin(x) + b cos(x) = amplitude sin(x + phase), amplitude >= 0 and phase in [-pi, 2 pi], x
// the angle along the circle. Circles that share a phase need it found once: along the circles
// around the axis (x = theta), (a, b) is sin phi times the frame's.
struct FacingWave {
  double amplitude;
  double phase;
};
FacingWave facing_wave(double a, double b);
FacingWave scaled_wave(const FacingWave& wave, double factor);  // of (factor a, factor b)
SampleStrips front_facing_strips(const FacingWave& wave, double c, int count);

}  // namespace donut
