// SPDX-License-Identifier: MIT
// The seed's method (baseline_renderer.hpp) as a whole process, for bench/run's pairs: N frames
// of W x H cells at T x P samples, 1/30 s of default spin apart, as `donut-tui --benchmark N
// --size WxH --samples TxP` draws them. Prints one line with the median and mean per frame.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "baseline_renderer.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/scene/model.hpp"

namespace {

int usage(const char* program) {
  std::fprintf(stderr, "usage: %s FRAMES WIDTHxHEIGHT THETAxPHI  (e.g. 2000 80x22 314x90)\n",
               program);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  int frames = 0, width = 0, height = 0, theta = 0, phi = 0;
  if (argc != 4 || std::sscanf(argv[1], "%d", &frames) != 1 ||
      std::sscanf(argv[2], "%dx%d", &width, &height) != 2 ||
      std::sscanf(argv[3], "%dx%d", &theta, &phi) != 2 || frames < 1 || width < 1 || height < 1 ||
      theta < 4 || phi < 4) {
    return usage(argv[0]);
  }
  const donut::LuminanceRamp& ramp = donut::built_in_ramp();
  donut::DonutState start;
  start.samples = donut::SampleCounts{theta, phi};
  donut::Model model(start, {width, height, 2.0}, donut::kDefaultFps);
  donut::bench::BaselineRenderer renderer;
  std::vector<double> micros(static_cast<std::size_t>(frames));
  renderer.render(model, ramp);  // warm up, as donut-tui --benchmark does
  const auto begin = Clock::now();
  for (double& time : micros) {
    const auto before = Clock::now();
    model.step();
    renderer.render(model, ramp);
    time = std::chrono::duration<double, std::micro>(Clock::now() - before).count();
  }
  const double total = std::chrono::duration<double, std::micro>(Clock::now() - begin).count();
  std::nth_element(micros.begin(), micros.begin() + frames / 2, micros.end());
  std::printf(
      "seed baseline: %dx%d, %dx%d samples, %d frames, median %.1f us, mean %.1f us per "
      "frame\n",
      width, height, theta, phi, frames, micros[static_cast<std::size_t>(frames / 2)],
      total / frames);
  return 0;
}
