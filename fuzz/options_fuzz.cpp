// SPDX-License-Identifier: MIT
// libFuzzer target: donut::parse_command_line on a command line made from the input, one
// argument per line (see fuzz_args.hpp).
//
// Besides "no crash, no sanitizer report, no exception", it checks what the program promises:
// - accepted options are all within the ranges the README gives, finite, and consistent
//   (--samples without --density, --frames only with --dump, one mode at a time, a unit light);
// - a refusal is exit status 2 with nothing for stdout and one line for stderr that starts
//   "donut-tui: " (no argument holds a newline, so any second line is the program's own);
// - --help and --version are status 0 with text on stdout and nothing on stderr.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "donut/math/angles.hpp"
#include "donut/options/options.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/sampling.hpp"
#include "donut/text/input_error.hpp"
#include "fuzz_args.hpp"
#include "fuzz_check.hpp"

namespace {

bool within(double value, double low, double high) {
  return std::isfinite(value) && value >= low && value <= high;
}

void check_options(const donut::Options& options) {
  const donut::DonutState& start = options.start;
  for (double rate : {start.rates.alpha, start.rates.beta, start.rates.gamma}) {
    DONUT_FUZZ_CHECK(within(rate, -donut::kMaxRate, donut::kMaxRate));
  }
  for (double angle : {start.angles.alpha, start.angles.beta, start.angles.gamma}) {
    DONUT_FUZZ_CHECK(within(angle, 0.0, donut::kTwoPi) && angle < donut::kTwoPi);
  }
  DONUT_FUZZ_CHECK(within(start.major_radius, donut::kMinMajorRadius, donut::kMaxMajorRadius));
  DONUT_FUZZ_CHECK(within(start.density, donut::kMinDensity, donut::kMaxDensity));
  if (start.samples) {
    DONUT_FUZZ_CHECK(start.samples->theta >= 4 && start.samples->theta <= 100000);
    DONUT_FUZZ_CHECK(start.samples->phi >= 4 && start.samples->phi <= 100000);
    DONUT_FUZZ_CHECK(start.samples->total() <= donut::kMaxSamples);
    DONUT_FUZZ_CHECK(start.density == 1.0);
  }
  DONUT_FUZZ_CHECK(options.fps >= donut::kMinFps && options.fps <= donut::kMaxFps);
  DONUT_FUZZ_CHECK(within(options.cell_aspect, donut::kMinCellAspect, donut::kMaxCellAspect));
  const donut::Vec3d& toward = options.start.toward_light;
  const double light = std::sqrt(toward.x * toward.x + toward.y * toward.y + toward.z * toward.z);
  DONUT_FUZZ_CHECK(std::isfinite(light) && std::abs(light - 1.0) < 1e-9);
  DONUT_FUZZ_CHECK(options.frames >= 1 && options.frames <= donut::kMaxFrames);
  DONUT_FUZZ_CHECK(options.frames == 1 || options.run == donut::kRunDump);
  DONUT_FUZZ_CHECK(options.width >= 1 && options.width <= donut::kMaxFrameSide);
  DONUT_FUZZ_CHECK(options.height >= 1 && options.height <= donut::kMaxFrameSide);
  if (options.benchmark_frames) {
    DONUT_FUZZ_CHECK(*options.benchmark_frames >= 1 &&
                     *options.benchmark_frames <= donut::kMaxBenchmarkFrames);
    DONUT_FUZZ_CHECK(options.run == donut::kRunBenchmark);
  }
  DONUT_FUZZ_CHECK(options.frame_log.empty() || options.run == donut::kRunInteractive);
}

void check_early_exit(const donut::EarlyExit& early) {
  if (early.code == 0) {
    DONUT_FUZZ_CHECK(!early.out.empty() && early.err.empty());
    return;
  }
  DONUT_FUZZ_CHECK(early.code == donut::kExitUsage);
  DONUT_FUZZ_CHECK(early.out.empty());
  DONUT_FUZZ_CHECK(early.err.rfind("donut-tui: ", 0) == 0);
  DONUT_FUZZ_CHECK(!early.err.empty() && early.err.back() == '\n');
  DONUT_FUZZ_CHECK(early.err.find('\n') == early.err.size() - 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = donut::parse_command_line(donut::fuzz::arguments_from(text));
  if (const auto* options = std::get_if<donut::Options>(&parsed)) {
    check_options(*options);
  } else {
    check_early_exit(std::get<donut::EarlyExit>(parsed));
  }
  return 0;
}
