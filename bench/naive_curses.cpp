// SPDX-License-Identifier: MIT
// The simplest correct ncurses program that draws donut-tui's donut: bench/run measures
// donut-tui's CPU at 30 fps side by side with it. Every 1/30 s it advances the model, computes
// the frame (text mode, the classic ramp, the default spin) the straightforward way, point by
// point as the seed describes it (baseline_renderer.hpp: every sample's sines, cosines and
// rotations every frame), and draws it the plain way: clear(), one mvaddch per covered cell,
// refresh(). With --fast-picture it computes the frame with donut-tui's own renderer instead, so
// that only its terminal side is plain. q quits; a resize refits the picture.

#include <curses.h>

#include <algorithm>
#include <chrono>
#include <clocale>

#include <cstring>

#include "baseline_renderer.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/scene/model.hpp"

int main(int argc, char** argv) {
  const bool fast_picture = argc > 1 && std::strcmp(argv[1], "--fast-picture") == 0;
  using Clock = std::chrono::steady_clock;
  std::setlocale(LC_ALL, "");
  const donut::LuminanceRamp& ramp = donut::built_in_ramp();
  initscr();
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  curs_set(0);
  donut::Model model(donut::DonutState{}, {COLS, LINES, 2.0}, donut::kDefaultFps);
  donut::FrameRenderer renderer;
  donut::bench::BaselineRenderer seed_method;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / donut::kDefaultFps));
  auto last = Clock::now();
  auto next_frame = last;
  for (;;) {
    const auto now = Clock::now();
    model.advance(std::chrono::duration<double>(now - last).count());
    last = now;
    const donut::CellFrame& frame =
        fast_picture ? renderer.render(model, ramp) : seed_method.render(model, ramp);
    clear();
    for (int y = 0; y < frame.height(); ++y) {
      for (int x = 0; x < frame.width(); ++x) {
        const char32_t glyph = frame.at(x, y).glyph;
        if (glyph != U' ') {
          mvaddch(y, x, static_cast<chtype>(glyph));
        }
      }
    }
    refresh();
    next_frame = std::max(next_frame + period, now);
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(next_frame - Clock::now());
    timeout(static_cast<int>(std::max<std::chrono::milliseconds::rep>(0, wait.count())));
    const int key = getch();
    if (key == 'q') {
      break;
    }
    if (key == KEY_RESIZE) {
      model.set_screen({COLS, LINES, 2.0});
    }
  }
  endwin();
  return 0;
}
