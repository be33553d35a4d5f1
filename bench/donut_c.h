// SPDX-License-Identifier: MIT
/* donut.c's two published algorithms, headless, written from the author's descriptions: the 2006
 * article "Donut math: how donut.c works" and the 2021 article "donut.c without a math library"
 * (a1k0n.net). They are what donut-tui's frame compute is measured against (bench/run).
 *
 * Both draw donut.c's frames: an 80x22 screen, a torus of radii 1 (tube) and 2 (ring) turned by
 * A about x and B about z, seen from 5 units away, the nearest point of each cell kept (a buffer
 * of 1/z), lit by the normal's dot product with (0, -1, -1) through ".,-~:;=!*#$@", A and B
 * stepped by 0.04 and 0.02 a frame. They differ only in where the sines and cosines come from. */
#ifndef DONUT_BENCH_DONUT_C_H
#define DONUT_BENCH_DONUT_C_H

#ifdef __cplusplus
extern "C" {
#endif

#define DONUT_C_COLUMNS 80
#define DONUT_C_ROWS 22
#define DONUT_C_CELLS (DONUT_C_COLUMNS * DONUT_C_ROWS)

/* 2006: every point calls sinf and cosf for its own angles and for A and B (GCC at -O2 keeps the
 * frame's and the tube circle's calls out of the inner loop and pairs each sine with its cosine:
 * one sincosf per point). The angles are floats stepped by adding 0.07 around the tube and 0.02
 * around the ring while below 6.28, which makes 90 x 315 points. */
struct donut_2006 {
  float a, b;
};
void donut_2006_start(struct donut_2006* donut);
void donut_2006_draw(const struct donut_2006* donut, char screen[DONUT_C_CELLS]);
void donut_2006_advance(struct donut_2006* donut);

/* 2021: no math library. Each cosine and sine pair starts at (1, 0) and is walked by a small fixed
 * rotation, renormalised every step: 90 steps of 0.07 around the tube, 314 of 0.02 around the
 * ring (90 x 314 points), and A and B walked the same way from frame to frame. */
struct donut_2021 {
  float cos_a, sin_a, cos_b, sin_b;
};
void donut_2021_start(struct donut_2021* donut);
void donut_2021_draw(const struct donut_2021* donut, char screen[DONUT_C_CELLS]);
void donut_2021_advance(struct donut_2021* donut);

#ifdef __cplusplus
}
#endif

#endif
