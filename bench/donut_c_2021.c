// SPDX-License-Identifier: MIT
/* donut.c without a math library (2021), headless: see donut_c.h. */
#include "donut_c.h"
#include "donut_c_plot.h"

/* Turns (*c, *s) by the small angle whose tangent is `step`, then pulls it back towards unit
 * length: one Newton step of 1/sqrt(c^2 + s^2) from 1, so rounding does not make it drift. The
 * step is a double, as published, so the turn is worked out in double. */
static inline void walk(double step, float* c, float* s) {
  const double c0 = *c, s0 = *s;
  *c = (float)(c0 - step * s0);
  *s = (float)(s0 + step * c0);
  const float correction = (3 - *c * *c - *s * *s) / 2;
  *c *= correction;
  *s *= correction;
}

void donut_2021_start(struct donut_2021* donut) {
  donut->cos_a = 1;
  donut->sin_a = 0;
  donut->cos_b = 1;
  donut->sin_b = 0;
}

void donut_2021_draw(const struct donut_2021* donut, char screen[DONUT_C_CELLS]) {
  donut_c_depth depth;
  donut_c_clear(screen, depth);
  struct donut_c_angles angles = {1,           0, 1, 0, donut->cos_a, donut->sin_a, donut->cos_b,
                                  donut->sin_b};
  for (int theta = 0; theta < 90; ++theta) {
    angles.cos_phi = 1;
    angles.sin_phi = 0;
    for (int phi = 0; phi < 314; ++phi) {
      donut_c_plot(&angles, screen, depth);
      walk(0.02, &angles.cos_phi, &angles.sin_phi);
    }
    walk(0.07, &angles.cos_theta, &angles.sin_theta);
  }
}

void donut_2021_advance(struct donut_2021* donut) {
  walk(0.04, &donut->cos_a, &donut->sin_a);
  walk(0.02, &donut->cos_b, &donut->sin_b);
}
