// SPDX-License-Identifier: MIT
/* What both donut.c programs do with one point of the torus once its sines and cosines are known
 * (the 2006 article's equations): turn it, project it, keep it if it is the nearest in its cell,
 * light it. Inlined into each program's loops, so the compiler sees the same code in both. */
#ifndef DONUT_BENCH_DONUT_C_PLOT_H
#define DONUT_BENCH_DONUT_C_PLOT_H

#include <string.h>

#include "donut_c.h"

/* The sines and cosines of one point: theta around the tube's circle, phi around the ring's axis,
 * and the frame's A (about x) and B (about z). */
struct donut_c_angles {
  float cos_theta, sin_theta, cos_phi, sin_phi, cos_a, sin_a, cos_b, sin_b;
};

/* 1/z of the nearest point drawn in each cell so far: 0 is infinitely far. */
typedef float donut_c_depth[DONUT_C_CELLS];

static inline void donut_c_clear(char screen[DONUT_C_CELLS], donut_c_depth depth) {
  memset(screen, ' ', DONUT_C_CELLS);
  memset(depth, 0, sizeof(donut_c_depth));
}

static inline void donut_c_plot(const struct donut_c_angles* p, char screen[DONUT_C_CELLS],
                                donut_c_depth depth) {
  /* The tube's circle (radius 1, 2 from the axis), swept about the z axis by phi: */
  const float circle_x = 2 + p->cos_theta, circle_y = p->sin_theta;
  const float x0 = circle_x * p->cos_phi, y0 = circle_x * p->sin_phi, z0 = circle_y;
  /* its normal, the same without the offset and radius: */
  const float nx0 = p->cos_theta * p->cos_phi, ny0 = p->cos_theta * p->sin_phi, nz0 = p->sin_theta;
  /* both turned by A about x, then by B about z: */
  const float y1 = y0 * p->cos_a - z0 * p->sin_a, z1 = y0 * p->sin_a + z0 * p->cos_a;
  const float x = x0 * p->cos_b - y1 * p->sin_b, y = x0 * p->sin_b + y1 * p->cos_b;
  const float ny1 = ny0 * p->cos_a - nz0 * p->sin_a, nz1 = ny0 * p->sin_a + nz0 * p->cos_a;
  const float ny = nx0 * p->sin_b + ny1 * p->cos_b;
  /* seen from 5 units away: 30 columns and 15 rows (cells are twice as tall) per unit at z = 1,
   * the screen's y pointing down; */
  const float one_over_z = 1 / (z1 + 5);
  const int column = (int)(40 + 30 * one_over_z * x);
  const int row = (int)(12 + 15 * one_over_z * y);
  /* lit from (0, -1, -1), above and in front: the dot product is at most sqrt 2, so 8 times it
   * indexes the twelve glyphs; anything facing away gets the dimmest. */
  const int level = (int)(8 * (-ny - nz1));
  if (row > 0 && row < DONUT_C_ROWS && column > 0 && column < DONUT_C_COLUMNS) {
    const int cell = column + DONUT_C_COLUMNS * row;
    if (one_over_z > depth[cell]) {
      depth[cell] = one_over_z;
      screen[cell] = ".,-~:;=!*#$@"[level > 0 ? level : 0];
    }
  }
}

#endif
