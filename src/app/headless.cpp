// SPDX-License-Identifier: MIT
#include "donut/app/headless.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/frame/ansi_frame.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "donut/scene/model.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/unicode_locale.hpp"

namespace donut {
namespace {

Model headless_model(const Options& options) {
  return Model(options.start, {options.width, options.height, options.cell_aspect}, options.fps,
               load_model(options));
}

// The most resident memory this process has used, from /proc/self/status, in KiB (0 if unknown).
long peak_resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) {
      return std::strtol(line.c_str() + 6, nullptr, 10);
    }
  }
  return 0;
}

// "40 s", "12 min 05 s", "2 h 41 min".
std::string duration_text(double seconds) {
  const auto whole = static_cast<long long>(std::max(0.0, std::round(seconds)));
  char text[48];
  if (whole < 60) {
    std::snprintf(text, sizeof text, "%lld s", whole);
  } else if (whole < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", whole / 60, whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld h %02lld min", whole / 3600, whole / 60 % 60);
  }
  return text;
}

// The progress line of a long benchmark: shown from `quiet_for` on, rewritten in place, wiped
// at the end so that the figures take its place.
class ProgressLine {
 public:
  ProgressLine(const BenchmarkProgress& progress, std::chrono::steady_clock::time_point start,
               int frames)
      : progress_(progress), start_(start), next_(start + progress.quiet_for), frames_(frames) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { wipe(); }

  void update(std::chrono::steady_clock::time_point now, int done) {
    if (progress_.out == nullptr || now < next_) {
      return;
    }
    next_ = now + progress_.every;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = elapsed / std::max(done, 1) * (frames_ - done);
    char text[160];
    std::snprintf(text, sizeof text, "donut-tui benchmark: frame %d of %d (%d%%), about %s left",
                  done, frames_, static_cast<int>(100.0 * done / frames_),
                  duration_text(left).c_str());
    // One write: back to the start, the line (cut to fit, or it would wrap and each rewrite
    // leave a line behind), and spaces over what is left of a longer one.
    std::string line = std::string("\r") + text;
    const std::size_t room = room_on_the_line();
    line.resize(std::min(line.size(), room + 1));
    const std::size_t columns = line.size() - 1;
    shown_ = std::min(shown_, room);
    line.append(shown_ > columns ? shown_ - columns : 0, ' ');
    *progress_.out << line << std::flush;
    shown_ = std::max(shown_, columns);
  }

  // Spaces over the line, and over the rest of the terminal's row where its width is known (a
  // ^C the terminal echoed there). Nothing once a write failed: a stopped terminal (Ctrl-S) held
  // it up until a signal cut it short, and another would wait the same way.
  void wipe() {
    if (progress_.out != nullptr && shown_ > 0 && *progress_.out) {
      const std::size_t room = room_on_the_line();
      const std::size_t blank = room < kUnknownWidth ? room : shown_;
      *progress_.out << '\r' << std::string(blank, ' ') << '\r' << std::flush;
    }
    shown_ = 0;
  }

 private:
  static constexpr std::size_t kUnknownWidth = 1000;

  // Columns the line may take: all but the last of the row (writing there may wrap).
  std::size_t room_on_the_line() const {
    const int width = progress_.columns ? progress_.columns() : 0;
    return width > 0 ? static_cast<std::size_t>(width - 1) : kUnknownWidth;
  }

  const BenchmarkProgress& progress_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point next_;
  int frames_;
  std::size_t shown_ = 0;  // columns of the progress line on the terminal
};

}  // namespace

void FrameTimes::add(std::chrono::microseconds time) {
  constexpr std::size_t kMicroBuckets = 100'000;  // 1 µs each, up to 100 ms
  constexpr std::size_t kMilliBuckets = 999'900;  // 1 ms each, from 100 ms to 1000 s
  const auto micros = static_cast<std::size_t>(std::max<std::int64_t>(0, time.count()));
  const auto count_in = [](std::vector<std::uint32_t>& buckets, std::size_t bucket) {
    if (bucket >= buckets.size()) {
      buckets.resize(bucket + 1, 0);
    }
    ++buckets[bucket];
  };
  if (micros < kMicroBuckets) {
    count_in(micros_, micros);
  } else {
    count_in(millis_, std::min(kMilliBuckets - 1, micros / 1000 - kMicroBuckets / 1000));
  }
  ++count_;
}

double FrameTimes::quantile_ms(double quantile) const {
  const auto wanted = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(quantile * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t bucket = 0; bucket < micros_.size(); ++bucket) {
    seen += micros_[bucket];
    if (seen >= wanted) {
      return (static_cast<double>(bucket) + 0.5) / 1000.0;
    }
  }
  for (std::size_t bucket = 0; bucket < millis_.size(); ++bucket) {
    seen += millis_[bucket];
    if (seen >= wanted) {
      return 100.0 + static_cast<double>(bucket) + 0.5;
    }
  }
  return 0.0;
}

LoadedMesh load_model(const Options& options) {
  if (options.model.empty()) {
    return {};
  }
  return {std::make_shared<const Mesh>(load_mesh_file(options.model)),
          std::filesystem::path(options.model).filename().string()};
}

void run_dump(const Options& options, const RampLibrary& ramps, std::ostream& out) {
  const ModeSpec& mode = mode_spec(options.start.mode);
  if (!unicode_locale()) {
    if (mode.needs_unicode) {
      throw InputError(needs_unicode_message(unshowable_mode(options.mode_origin, mode.name),
                                             "use --mode text"));
    }
    if (const LuminanceRamp& ramp = ramps[options.start.ramp]; !ramp.ascii_only()) {
      throw InputError(needs_unicode_message(unshowable_ramp(options.ramp_origin, ramp.name()),
                                             "choose another ramp"));
    }
  }
  Model model = headless_model(options);
  for (int frame = 1; frame < options.frames; ++frame) {
    model.step();  // 1 / fps, paused or not
  }
  FrameRenderer renderer;
  const std::size_t palette = model.state().palette;
  const CellFrame& frame =
      renderer.render(model, ramps[model.state().ramp], palette != kPaletteOff);
  out << (palette == kPaletteOff ? frame.to_text() : to_ansi(frame, palette, options.dump_depth));
}

void run_benchmark(const Options& options, const RampLibrary& ramps, std::ostream& out,
                   const BenchmarkProgress& progress) {
  using Clock = std::chrono::steady_clock;
  Model model = headless_model(options);
  FrameRenderer renderer;
  const LuminanceRamp& ramp = ramps[model.state().ramp];
  const bool colour = model.state().palette != kPaletteOff;
  const int frames = options.benchmark_frames.value_or(1);
  FrameTimes times;
  renderer.render(model, ramp, colour);  // warm up: first-touch allocations
  const auto start = Clock::now();
  ProgressLine progress_line(progress, start, frames);
  const auto interrupted = [&progress] {
    return progress.interrupted_by != nullptr && *progress.interrupted_by != 0;
  };
  for (int frame = 0; frame < frames; ++frame) {
    if (interrupted()) {
      return;  // the line wiped on the way out
    }
    const auto before = Clock::now();
    model.step();
    renderer.render(model, ramp, colour);
    const auto after = Clock::now();
    times.add(std::chrono::duration_cast<std::chrono::microseconds>(after - before));
    progress_line.update(after, frame + 1);
  }
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  progress_line.wipe();
  if (interrupted()) {
    return;  // after the last frame, but before the figures
  }
  const SampleCounts counts = model.sample_counts();
  char line[256];
  std::snprintf(line, sizeof line,
                "donut-tui benchmark: %dx%d, %dx%d samples, %d frame%s: %.0f fps, median %.3f ms, "
                "p99 %.3f ms per frame, peak RSS %.1f MiB\n",
                options.width, options.height, counts.theta, counts.phi, frames,
                frames == 1 ? "" : "s", frames / total, times.quantile_ms(0.5),
                times.quantile_ms(0.99), static_cast<double>(peak_resident_kib()) / 1024.0);
  out << line;
}

}  // namespace donut
