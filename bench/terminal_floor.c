// SPDX-License-Identifier: MIT
/* A 30 fps loop on a terminal that computes and draws nothing: it waits in ppoll() on its
 * terminal until the next 1/30 s deadline, as donut-tui does (a frame that is late starts the
 * count again from now, as donut-tui's does, instead of catching up), and then writes BYTES bytes
 * (a cursor-home and printable characters) in one write(), as donut-tui writes a frame. No
 * curses, no picture. bench/run measures its CPU side by side with donut-tui's: the part of
 * donut-tui's CPU that waking and writing alone cost on the machine. q quits.
 *
 *   donut_terminal_floor BYTES
 */
#define _GNU_SOURCE
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

enum { kMaxBytes = 65536 };
static const long kFramePeriodNs = 1000000000L / 30;

static long long nanoseconds_until(const struct timespec* deadline) {
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (long long)(deadline->tv_sec - now.tv_sec) * 1000000000LL +
         (deadline->tv_nsec - now.tv_nsec);
}

static void add_period(struct timespec* deadline) {
  deadline->tv_nsec += kFramePeriodNs;
  if (deadline->tv_nsec >= 1000000000L) {
    deadline->tv_nsec -= 1000000000L;
    ++deadline->tv_sec;
  }
}

/* Waits for the deadline; returns 0 when q was pressed. */
static int wait_until(const struct timespec* deadline) {
  for (;;) {
    const long long left = nanoseconds_until(deadline);
    if (left <= 0) {
      return 1;
    }
    const struct timespec timeout = {(time_t)(left / 1000000000LL), (long)(left % 1000000000LL)};
    struct pollfd input = {STDIN_FILENO, POLLIN, 0};
    if (ppoll(&input, 1, &timeout, NULL) > 0) {
      char key = 0;
      if (read(STDIN_FILENO, &key, 1) != 1 || key == 'q') {
        return 0;
      }
    }
  }
}

int main(int argc, char** argv) {
  char* end = NULL;
  const long bytes = argc == 2 ? strtol(argv[1], &end, 10) : 0;
  if (argc != 2 || *end != '\0' || bytes < 4 || bytes > kMaxBytes) {
    fprintf(stderr, "usage: donut_terminal_floor BYTES (4 to %d)\n", kMaxBytes);
    return 2;
  }
  struct termios saved;
  const int is_terminal = tcgetattr(STDIN_FILENO, &saved) == 0;
  if (is_terminal) {
    struct termios raw = saved;
    raw.c_lflag &= (tcflag_t) ~(ICANON | ECHO);
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  }
  static char block[kMaxBytes];
  struct timespec deadline;
  clock_gettime(CLOCK_MONOTONIC, &deadline);
  for (unsigned long frame = 0;; ++frame) {
    const char* const glyphs = ".,-~:;=!*#$@";
    block[0] = '\033';
    block[1] = '[';
    block[2] = 'H';
    for (long i = 3; i < bytes; ++i) {
      block[i] = glyphs[(frame + (unsigned long)i) % 12];
    }
    if (write(STDOUT_FILENO, block, (size_t)bytes) != bytes) {
      break;
    }
    add_period(&deadline);
    if (nanoseconds_until(&deadline) < 0) {  // fell behind: a period from now, not a rush
      clock_gettime(CLOCK_MONOTONIC, &deadline);
      add_period(&deadline);
    }
    if (!wait_until(&deadline)) {
      break;
    }
  }
  if (is_terminal) {
    tcsetattr(STDIN_FILENO, TCSANOW, &saved);
  }
  return 0;
}
