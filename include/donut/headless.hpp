#pragma once

#include <ostream>

#include "donut/options.hpp"
#include "donut/ramp.hpp"

namespace donut {

// --dump: frame k is at the start angles plus k / fps seconds of turning; writes frame N - 1 as
// exactly `height` lines of exactly `width` cells.
void run_dump(const Options& options, const RampLibrary& ramps, std::ostream& out);

// --benchmark N: renders N whole frames (transform, depth test, lighting, glyphs) and prints one
// line with frames per second, the median and 99th percentile time per frame and the peak
// resident memory of the process.
void run_benchmark(const Options& options, const RampLibrary& ramps, std::ostream& out);

}  // namespace donut
