// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <csignal>
#include <cstdint>
#include <functional>
#include <ostream>
#include <vector>

#include "donut/options/options.hpp"
#include "donut/ramps/ramp.hpp"

namespace donut {

// --model's mesh, read from its file and named by the file's base name, or none without
// --model. The runs that draw read it at their start (the interactive one before the terminal
// changes); a file that cannot be drawn is an InputError naming it.
LoadedMesh load_model(const Options& options);

// --dump: frame k is at the start angles plus k / fps seconds of turning; writes frame N - 1 as
// exactly `height` lines of exactly `width` cells.
void run_dump(const Options& options, const RampLibrary& ramps, std::ostream& out);

// Where a long benchmark says how far it has come: one line, rewritten in place (\r) and wiped
// before the figures. Nothing for runs shorter than `quiet_for`.
struct BenchmarkProgress {
  std::ostream* out = nullptr;  // a terminal, or nowhere
  std::chrono::steady_clock::duration quiet_for = std::chrono::seconds(2);
  std::chrono::steady_clock::duration every = std::chrono::milliseconds(250);
  // The terminal's width now, which the line is cut to fit and the wipe covers; 0 if unknown.
  std::function<int()> columns;
  // A signal number a handler sets: the run stops before the next frame, wipes its line and
  // prints nothing.
  const volatile std::sig_atomic_t* interrupted_by = nullptr;
};

// A benchmark's frame times, for their median and 99th percentile: microsecond buckets below
// 100 ms, millisecond buckets from there to 1000 s (the last takes anything slower). Each grows
// to its slowest frame's bucket: at most 4.4 MB however many frames run, and nothing to zero
// at the start.
class FrameTimes {
 public:
  void add(std::chrono::microseconds time);
  // The time in ms, at its bucket's middle, below which `quantile` of the frames fall; 0 with
  // no frames.
  double quantile_ms(double quantile) const;

 private:
  std::vector<std::uint32_t> micros_;
  std::vector<std::uint32_t> millis_;
  std::uint64_t count_ = 0;
};

// --benchmark N: renders N whole frames (transform, depth test, lighting, glyphs) and prints one
// line with frames per second, the median and 99th percentile time per frame and the peak
// resident memory of the process.
void run_benchmark(const Options& options, const RampLibrary& ramps, std::ostream& out,
                   const BenchmarkProgress& progress = {});

}  // namespace donut
