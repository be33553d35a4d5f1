// SPDX-License-Identifier: MIT
/* donut.c as published in 2006, headless: see donut_c.h. */
#include <math.h>

#include "donut_c.h"
#include "donut_c_plot.h"

void donut_2006_start(struct donut_2006* donut) {
  donut->a = 0;
  donut->b = 0;
}

void donut_2006_draw(const struct donut_2006* donut, char screen[DONUT_C_CELLS]) {
  donut_c_depth depth;
  donut_c_clear(screen, depth);
  /* Locals, as published: the screen's stores cannot alias them, so the compiler may hoist. */
  const float a = donut->a, b = donut->b;
  /* Float angles compared with and stepped by double constants, as published: 90 x 315 points. */
  for (float theta = 0; (double)theta < 6.28; theta = (float)((double)theta + 0.07)) {
    for (float phi = 0; (double)phi < 6.28; phi = (float)((double)phi + 0.02)) {
      /* Every sine and cosine asked for at every point, as published. */
      const struct donut_c_angles angles = {cosf(theta), sinf(theta), cosf(phi), sinf(phi),
                                            cosf(a),     sinf(a),     cosf(b),   sinf(b)};
      donut_c_plot(&angles, screen, depth);
    }
  }
}

void donut_2006_advance(struct donut_2006* donut) {
  donut->a = (float)((double)donut->a + 0.04);
  donut->b = (float)((double)donut->b + 0.02);
}
