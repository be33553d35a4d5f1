// SPDX-License-Identifier: MIT
/* CTest bench.donut_c_agreement (label unit): the two donut.c programs draw donut.c's frames.
 *
 * The 2006 program's first frame is checked against what the geometry says (a ring face-on,
 * lit from above); the 2021 program is checked against the 2006 one frame by frame. The 2021
 * walk turns each angle by atan(step), not step, so it falls behind: 0.0699 rad a step around
 * the tube instead of 0.07, and A 2.1e-5 rad a frame behind. The frames agree closely at first
 * and drift apart slowly; the thresholds below are what they reach, with a little room. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "donut_c.h"

static const char kRamp[] = ".,-~:;=!*#$@";

/* A cell's brightness level, 0 to 11, or -1 when blank. */
static int level_of(char cell) {
  const char* found = cell == ' ' ? NULL : strchr(kRamp, cell);
  return found == NULL ? -1 : (int)(found - kRamp);
}

static int failures = 0;

static void expect(int ok, const char* what, double value, double limit) {
  printf("%s %s: %.4f (limit %.4f)\n", ok ? "ok  " : "FAIL", what, value, limit);
  failures += ok ? 0 : 1;
}

/* Frame 0 has A = B = 0: the ring's axis points at the viewer, so the picture is an annulus
 * about (40, 12), 30 columns per unit at z = 1 (rows count double). Its radii are
 * 30 (2 + cos t) / (5 + sin t) at the extremes over t: 5.9 and 18.6 columns; a cell's corner is
 * up to one column and two half-rows off. Lit from above and in front, the ring's top edge
 * (normal up and towards the viewer) is bright and its bottom edge (normal down) dark. */
static void check_first_frame(const char screen[DONUT_C_CELLS]) {
  int stray = 0, holes = 0, top = -1, bottom = -1;
  for (int row = 0; row < DONUT_C_ROWS; ++row) {
    for (int column = 0; column < DONUT_C_COLUMNS; ++column) {
      const double dx = column + 0.5 - 40, dy = 2 * (row + 0.5 - 12);
      const double radius = sqrt(dx * dx + dy * dy);
      const int level = level_of(screen[column + DONUT_C_COLUMNS * row]);
      if (level >= 0 && (radius < 5.9 - 2.3 || radius > 18.6 + 2.3)) {
        ++stray;
      }
      if (level < 0 && radius > 8 && radius < 16) {
        ++holes;
      }
      if (level >= 0 && column == 40) {
        top = top < 0 ? level : top;
        bottom = level;
      }
    }
  }
  expect(stray == 0, "2006 frame 0: covered cells outside the ring's annulus", stray, 0);
  expect(holes == 0, "2006 frame 0: blank cells well inside the annulus", holes, 0);
  expect(top - bottom >= 6, "2006 frame 0, column 40: top edge brighter than the bottom (levels)",
         top - bottom, 6);
}

struct agreement {
  double equal;      /* cells with the same glyph */
  double same_shape; /* cells both blank or both drawn */
  double within_one; /* both blank, or both drawn at most one level apart */
};

static struct agreement compare(const char a[DONUT_C_CELLS], const char b[DONUT_C_CELLS]) {
  int equal = 0, same_shape = 0, within_one = 0;
  for (int cell = 0; cell < DONUT_C_CELLS; ++cell) {
    const int la = level_of(a[cell]), lb = level_of(b[cell]);
    equal += la == lb;
    if ((la < 0) == (lb < 0)) {
      ++same_shape;
      within_one += la < 0 || abs(la - lb) <= 1;
    }
  }
  const struct agreement result = {(double)equal / DONUT_C_CELLS,
                                   (double)same_shape / DONUT_C_CELLS,
                                   (double)within_one / DONUT_C_CELLS};
  return result;
}

static struct agreement worst_of(struct agreement worst, struct agreement frame) {
  worst.equal = fmin(worst.equal, frame.equal);
  worst.same_shape = fmin(worst.same_shape, frame.same_shape);
  worst.within_one = fmin(worst.within_one, frame.within_one);
  return worst;
}

int main(void) {
  struct donut_2006 old;
  struct donut_2021 new;
  donut_2006_start(&old);
  donut_2021_start(&new);
  char a[DONUT_C_CELLS], b[DONUT_C_CELLS];
  struct agreement first = {1, 1, 1}, early = {1, 1, 1}, all = {1, 1, 1};
  for (int frame = 0; frame < 2000; ++frame) {
    donut_2006_draw(&old, a);
    donut_2021_draw(&new, b);
    const struct agreement now = compare(a, b);
    if (frame == 0) {
      check_first_frame(a);
      first = now;
    }
    if (frame < 300) {
      early = worst_of(early, now);
    }
    all = worst_of(all, now);
    donut_2006_advance(&old);
    donut_2021_advance(&new);
  }
  expect(first.equal >= 0.97, "frame 0: equal cells", first.equal, 0.97);
  expect(first.within_one >= 1.0, "frame 0: cells within one level", first.within_one, 1.0);
  expect(early.within_one >= 0.99, "frames 0-299, worst: cells within one level", early.within_one,
         0.99);
  expect(early.equal >= 0.93, "frames 0-299, worst: equal cells", early.equal, 0.93);
  expect(all.same_shape >= 0.97, "frames 0-1999, worst: both blank or both drawn", all.same_shape,
         0.97);
  expect(all.within_one >= 0.96, "frames 0-1999, worst: cells within one level", all.within_one,
         0.96);
  printf("frames 0-1999, worst: %.2f%% of cells equal\n", 100 * all.equal);
  return failures == 0 ? 0 : 1;
}
