// SPDX-License-Identifier: MIT
/* donut.c headless: draws N frames (2000 unless told) as fast as it can into its screen buffer,
 * no sleeping and no terminal, so timing the whole process times the drawing. Prints one line:
 * the median and mean time per frame and a checksum of every frame (so no frame can be left
 * undrawn); --print also prints the last frame. Built twice, as donut_c_2006 and donut_c_2021. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "donut_c.h"

#if DONUT_C_YEAR == 2006
#define DONUT_STATE donut_2006
#define DONUT_START donut_2006_start
#define DONUT_DRAW donut_2006_draw
#define DONUT_ADVANCE donut_2006_advance
#elif DONUT_C_YEAR == 2021
#define DONUT_STATE donut_2021
#define DONUT_START donut_2021_start
#define DONUT_DRAW donut_2021_draw
#define DONUT_ADVANCE donut_2021_advance
#else
#error "DONUT_C_YEAR must be 2006 or 2021"
#endif

static double now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static int by_value(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* Folds a frame into the checksum eight cells at a time, cheap next to drawing it. */
static uint64_t mix(uint64_t checksum, const char screen[DONUT_C_CELLS]) {
  for (int cell = 0; cell < DONUT_C_CELLS; cell += 8) {
    uint64_t word;
    memcpy(&word, screen + cell, sizeof word);
    checksum = (checksum ^ word) * 0x100000001b3u;
  }
  return checksum;
}

static int usage(const char* program) {
  fprintf(stderr, "usage: %s [FRAMES] [--print]  (FRAMES 1 to 10000000, 2000 unless told)\n",
          program);
  return 2;
}

int main(int argc, char** argv) {
  long frames = 2000;
  int print = 0;
  for (int i = 1; i < argc; ++i) {
    char* end = NULL;
    if (strcmp(argv[i], "--print") == 0) {
      print = 1;
    } else if ((frames = strtol(argv[i], &end, 10)) < 1 || frames > 10000000 || *end != '\0') {
      return usage(argv[0]);
    }
  }
  double* times = malloc((size_t)frames * sizeof *times);
  if (times == NULL) {
    fprintf(stderr, "%s: out of memory\n", argv[0]);
    return 1;
  }
  struct DONUT_STATE donut;
  DONUT_START(&donut);
  char screen[DONUT_C_CELLS];
  uint64_t checksum = 0;
  const double start = now_ns();
  for (long frame = 0; frame < frames; ++frame) {
    const double before = now_ns();
    DONUT_DRAW(&donut, screen);
    DONUT_ADVANCE(&donut);
    times[frame] = now_ns() - before;
    checksum = mix(checksum, screen);
  }
  const double total = now_ns() - start;
  qsort(times, (size_t)frames, sizeof *times, by_value);
  printf("donut.c %d: %ld frames, median %.1f us, mean %.1f us per frame, checksum %016llx\n",
         DONUT_C_YEAR, frames, times[frames / 2] / 1e3, total / (double)frames / 1e3,
         (unsigned long long)checksum);
  if (print) {
    for (int row = 0; row < DONUT_C_ROWS; ++row) {
      printf("%.*s\n", DONUT_C_COLUMNS, screen + row * DONUT_C_COLUMNS);
    }
  }
  free(times);
  return 0;
}
