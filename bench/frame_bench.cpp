// SPDX-License-Identifier: MIT
// Frame compute benchmarks (issues 3 and 11): per stage and whole, the seed's method and donut.c's
// two published programs in the same harness, every render mode, and the scaling sweeps. Before any
// benchmark runs, the seed's method is checked to draw the same picture as the fast path, so that
// the ratio compares like with like; `--check-only` runs just that check (CTest does).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "baseline_renderer.hpp"
#include "donut/colour/palette.hpp"
#include "donut/frame/composers.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/render/rasterizer.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/render_mode.hpp"
#include "donut_c.h"

namespace donut::bench {
namespace {

// Every benchmark turns the donut at the default rates, one 1/30 s frame per iteration, through
// the same 10 s of spin (then starts it again), so each stage sees the same mix of orientations:
// about two turns about x, one about z and half a turn about y.
constexpr int kFps = 30;
constexpr int kCycleFrames = 300;

struct Setup {
  std::string name;
  int width;
  int height;
  std::optional<SampleCounts> samples;  // automatic density when empty
  // Too few samples for the screen: the picture has holes, which show the back of the torus in
  // donut.c's method (no back-face test) and nothing in the fast path.
  bool grid_has_holes = false;
};

const std::vector<Setup>& stage_setups() {
  static const std::vector<Setup> setups = {
      {"80x24", 80, 24, std::nullopt},
      {"200x60", 200, 60, std::nullopt},
      {"400x150", 400, 150, std::nullopt},
      // donut.c's own sampling, `--samples 314x90`: 314 steps around the ring (theta), 90 around
      // the tube (phi), so 314 short rings.
      {"80x22_314x90", 80, 22, SampleCounts{314, 90}},
      // The same counts the other way round, `--samples 90x314`: 90 long rings, the same number
      // of samples, so the two tell the per-ring cost from the per-sample cost. Only 90 rings
      // across a ring some 150 cells round: gaps between the rings.
      {"80x22_90x314", 80, 22, SampleCounts{90, 314}, true},
  };
  return setups;
}

// The default start, at `samples` (automatic when empty) and in `mode`.
DonutState start_with(std::optional<SampleCounts> samples, RenderMode mode = RenderMode::Text) {
  DonutState start;
  start.samples = samples;
  start.mode = mode;
  return start;
}

Model make_model(const Setup& setup) {
  return Model(start_with(setup.samples), {setup.width, setup.height, 2.0}, kFps);
}

// One frame of spin; back to the start after kCycleFrames.
class Spin {
 public:
  explicit Spin(Model& model) : model_(model) {}
  void next() {
    if (++frame_ == kCycleFrames) {
      model_.reset();
      frame_ = 0;
    }
    model_.advance(1.0 / kFps);
  }

 private:
  Model& model_;
  int frame_ = 0;
};

const LuminanceRamp& classic_ramp() {
  return built_in_ramp();
}

void count_samples(benchmark::State& state, const Model& model) {
  state.counters["samples"] = static_cast<double>(model.sample_counts().total());
  state.counters["theta"] = model.sample_counts().theta;
  state.counters["phi"] = model.sample_counts().phi;
}

// The frames `renderer` draws of `model` (render(model, ramp, more...)), spun on between them.
template <typename Renderer, typename... More>
void time_frames(benchmark::State& state, Model& model, Renderer& renderer, More... more) {
  Spin spin(model);
  // One frame first, so that the figure is the steady state: the first frame of a surface copies
  // its grid's samples into the renderer (GridRasterizer), once.
  renderer.render(model, classic_ramp(), more...);
  for (auto _ : state) {
    spin.next();
    benchmark::DoNotOptimize(renderer.render(model, classic_ramp(), more...).row(0));
    benchmark::ClobberMemory();
  }
  count_samples(state, model);
}

// One pass of the rasterizer per iteration, chosen at compile time so the call is direct:
// transform = T per ring, the visible arc, the projection pass (Rasterizer::transform_only);
// rasterize = the same plus the depth test (Rasterizer::draw).
using RasterPass = void (Rasterizer::*)(const PristineCloud&, const EulerAngles&, const Scene&,
                                        Raster&);

template <RasterPass kPass>
void raster_stage(benchmark::State& state, const Setup& setup) {
  Model model = make_model(setup);
  Spin spin(model);
  Rasterizer rasterizer;
  Raster raster(model.viewport());
  const Scene scene{model.mapping(), kLightFromViewer};
  for (auto _ : state) {
    spin.next();
    (rasterizer.*kPass)(model.cloud(), model.angles(), scene, raster);
    benchmark::ClobberMemory();
  }
  count_samples(state, model);
}

// glyphs = compose_text, over rasters drawn at eight orientations spread over the cycle.
void glyphs_stage(benchmark::State& state, const Setup& setup) {
  Model model = make_model(setup);
  Spin spin(model);
  FrameRenderer renderer;
  std::vector<Raster> rasters;
  for (int frame = 0; frame < kCycleFrames; ++frame) {
    if (frame % (kCycleFrames / 8) == 0 && rasters.size() < 8) {
      rasters.push_back(renderer.rasterize(model));
    }
    spin.next();
  }
  CellFrame text;
  std::size_t next = 0;
  const LuminanceRamp& ramp = classic_ramp();
  for (auto _ : state) {
    compose_text(rasters[next], {&ramp}, text);
    next = (next + 1) % rasters.size();
    benchmark::DoNotOptimize(text.row(0));
    benchmark::ClobberMemory();
  }
  count_samples(state, model);
}

// frame = Model::advance + FrameRenderer::render, what every frame of the program costs once
// warmed up: the model started from `start` on a width x height screen, in colour or monochrome.
void whole_frame(benchmark::State& state, const DonutState& start, int width, int height,
                 bool colour = false) {
  Model model(start, {width, height, 2.0}, kFps);
  FrameRenderer renderer;
  time_frames(state, model, renderer, colour);
}

// baseline = the same frame by donut.c's method (baseline_renderer.hpp), with or without the
// per-sample back-face test.
void baseline_frame(benchmark::State& state, const Setup& setup, BackFaces back_faces) {
  Model model = make_model(setup);
  BaselineRenderer renderer(back_faces);
  time_frames(state, model, renderer);
}

// A whole frame in each render mode at the automatic density, monochrome.
void mode_frame(benchmark::State& state, RenderMode mode, int width, int height) {
  whole_frame(state, start_with(std::nullopt, mode), width, height);
}

// A whole frame of each surface of the table at its defaults and the automatic density,
// monochrome (issue 19's budget: each at most twice the torus's).
void surface_frame(benchmark::State& state, std::size_t shape, RenderMode mode, int width,
                   int height) {
  DonutState start = start_with(std::nullopt, mode);
  start.shape = shape;
  whole_frame(state, start, width, height);
}

// A whole frame in colour under a low light from the side ("right"), with the self-shadowing on
// or off, to measure what the shadows cost in each mode.
void shadow_frame(benchmark::State& state, RenderMode mode, int width, int height, bool shadows) {
  DonutState start = start_with(std::nullopt, mode);
  start.palette = kPaletteOff + 1;
  start.light = 3;
  start.toward_light = light_presets()[3].toward;
  start.shadows = shadows;
  whole_frame(state, start, width, height, true);
}

// donut.c's frames (donut_c.h): one frame drawn and the angles stepped per iteration, started
// afresh every 2000 frames (what bench/run's processes draw).
template <typename Donut, void (*kStart)(Donut*), void (*kDraw)(const Donut*, char*),
          void (*kAdvance)(Donut*)>
void donut_c_frame(benchmark::State& state) {
  Donut donut;
  kStart(&donut);
  char screen[DONUT_C_CELLS];
  int frame = 0;
  for (auto _ : state) {
    if (++frame == 2000) {
      kStart(&donut);
      frame = 0;
    }
    kDraw(&donut, screen);
    kAdvance(&donut);
    benchmark::DoNotOptimize(screen);
    benchmark::ClobberMemory();
  }
}

// Time per frame against the sample count, into one 200x60 raster: theta = 3 phi, from 12 288
// to 3.1 million samples.
void sample_sweep(benchmark::State& state) {
  const SampleCounts counts{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  whole_frame(state, start_with(counts), 200, 60);
}

// Time per frame against the terminal size, automatic density.
void size_sweep(benchmark::State& state) {
  whole_frame(state, start_with(std::nullopt), static_cast<int>(state.range(0)),
              static_cast<int>(state.range(1)));
}

// How closely the baseline's picture matches the fast path's over the cycle.
struct Agreement {
  double worst_cells = 1.0;    // the worst frame: equal cells / all cells
  double worst_covered = 1.0;  // the worst frame: equal cells / cells either one covers
  double mean_cells = 0.0;
};

Agreement compare_with_baseline(const Setup& setup, BackFaces back_faces) {
  Model model = make_model(setup);
  Spin spin(model);
  FrameRenderer fast;
  BaselineRenderer baseline(back_faces);
  Agreement agreement;
  int frames = 0;
  for (int frame = 0; frame < kCycleFrames; ++frame, spin.next()) {
    if (frame % 10 != 0) {
      continue;
    }
    const CellFrame& a = fast.render(model, classic_ramp());
    const CellFrame& b = baseline.render(model, classic_ramp());
    long equal = 0, covered = 0, equal_covered = 0, cells = 0;
    for (int row = 0; row < a.height(); ++row) {
      for (int x = 0; x < a.width(); ++x) {
        const char32_t ra = a.at(x, row).glyph;
        const char32_t rb = b.at(x, row).glyph;
        const bool same = ra == rb;
        const bool any = ra != U' ' || rb != U' ';
        ++cells;
        equal += same ? 1 : 0;
        covered += any ? 1 : 0;
        equal_covered += same && any ? 1 : 0;
      }
    }
    const double share = cells > 0 ? static_cast<double>(equal) / static_cast<double>(cells) : 0.0;
    const double share_covered =
        covered > 0 ? static_cast<double>(equal_covered) / static_cast<double>(covered) : 1.0;
    agreement.worst_cells = std::min(agreement.worst_cells, share);
    agreement.worst_covered = std::min(agreement.worst_covered, share_covered);
    agreement.mean_cells += share;
    ++frames;
  }
  agreement.mean_cells /= frames;
  return agreement;
}

// The fairness check: at least 99% of the cells equal in every compared frame. Where the grid
// has holes only the baseline with the back-face test must agree; donut.c's is reported.
constexpr double kRequiredAgreement = 0.99;

bool check_baseline_agrees() {
  bool all_agree = true;
  for (const Setup& setup : stage_setups()) {
    for (const BackFaces back_faces : {BackFaces::Draw, BackFaces::Skip}) {
      const char* kind = back_faces == BackFaces::Draw ? "baseline" : "baseline_culled";
      const Agreement agreement = compare_with_baseline(setup, back_faces);
      const bool required = back_faces == BackFaces::Skip || !setup.grid_has_holes;
      const bool agrees = agreement.worst_cells >= kRequiredAgreement;
      all_agree = all_agree && (agrees || !required);
      char summary[160];
      std::snprintf(summary, sizeof summary, "%.4f %.4f %.4f %d", agreement.worst_cells,
                    agreement.mean_cells, agreement.worst_covered, required ? 1 : 0);
      // Read back by bench/run from the JSON context: worst and mean share of equal cells, worst
      // share of the covered cells, whether it is required.
      benchmark::AddCustomContext(std::string("agreement/") + kind + "/" + setup.name, summary);
      std::fprintf(stderr,
                   "%s vs fast path, %s: %.2f%% of cells equal in the worst frame (mean %.2f%%; "
                   "%.2f%% of covered cells) %s\n",
                   kind, setup.name.c_str(), 100.0 * agreement.worst_cells,
                   100.0 * agreement.mean_cells, 100.0 * agreement.worst_covered,
                   agrees     ? "ok"
                   : required ? "TOO DIFFERENT"
                              : "differs (holes in the grid)");
    }
  }
  return all_agree;
}

// The least time of the repetitions: on a shared machine the best estimate of what the code
// costs, since other processes only ever add to it.
double least(const std::vector<double>& times) {
  return *std::min_element(times.begin(), times.end());
}

void register_benchmarks() {
  for (const Setup& setup : stage_setups()) {
    benchmark::RegisterBenchmark(("transform/" + setup.name).c_str(),
                                 raster_stage<&Rasterizer::transform_only>, setup)
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("min", least);
    benchmark::RegisterBenchmark(("rasterize/" + setup.name).c_str(),
                                 raster_stage<&Rasterizer::draw>, setup)
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("min", least);
    benchmark::RegisterBenchmark(("glyphs/" + setup.name).c_str(), glyphs_stage, setup)
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("min", least);
    benchmark::RegisterBenchmark(("frame/" + setup.name).c_str(), whole_frame,
                                 start_with(setup.samples), setup.width, setup.height, false)
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("min", least);
    benchmark::RegisterBenchmark(("baseline/" + setup.name).c_str(), baseline_frame, setup,
                                 BackFaces::Draw)
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("min", least);
    benchmark::RegisterBenchmark(("baseline_culled/" + setup.name).c_str(), baseline_frame, setup,
                                 BackFaces::Skip)
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("min", least);
  }
  benchmark::RegisterBenchmark(
      "donut_c_2006/80x22",
      donut_c_frame<donut_2006, donut_2006_start, donut_2006_draw, donut_2006_advance>)
      ->Unit(benchmark::kMicrosecond)
      ->ComputeStatistics("min", least);
  benchmark::RegisterBenchmark(
      "donut_c_2021/80x22",
      donut_c_frame<donut_2021, donut_2021_start, donut_2021_draw, donut_2021_advance>)
      ->Unit(benchmark::kMicrosecond)
      ->ComputeStatistics("min", least);
  for (const ModeSpec& mode : render_modes()) {
    for (const auto& [width, height] : std::array<std::array<int, 2>, 2>{{{80, 24}, {200, 60}}}) {
      const std::string name = "mode/" + std::string(mode.name) + "/" + std::to_string(width) +
                               "x" + std::to_string(height);
      benchmark::RegisterBenchmark(name.c_str(), mode_frame, mode.mode, width, height)
          ->Unit(benchmark::kMicrosecond)
          ->ComputeStatistics("min", least);
    }
  }
  for (std::size_t shape = 0; shape < surface_table().size(); ++shape) {
    for (const auto& [mode, width, height] :
         {std::tuple{RenderMode::Text, 80, 24}, std::tuple{RenderMode::Braille, 200, 60}}) {
      const std::string name = "surface/" + std::string(surface_table()[shape].name) + "/" +
                               std::string(mode_spec(mode).name) + "/" + std::to_string(width) +
                               "x" + std::to_string(height);
      benchmark::RegisterBenchmark(name.c_str(), surface_frame, shape, mode, width, height)
          ->Unit(benchmark::kMicrosecond)
          ->ComputeStatistics("min", least);
    }
  }
  for (const ModeSpec& mode : render_modes()) {
    for (const auto& [width, height] : std::array<std::array<int, 2>, 2>{{{80, 24}, {200, 60}}}) {
      for (const bool shadows : {false, true}) {
        const std::string name = "shadows/" + std::string(mode.name) + "/" + std::to_string(width) +
                                 "x" + std::to_string(height) + (shadows ? "/on" : "/off");
        benchmark::RegisterBenchmark(name.c_str(), shadow_frame, mode.mode, width, height, shadows)
            ->Unit(benchmark::kMicrosecond)
            ->ComputeStatistics("min", least);
      }
    }
  }
  auto* samples = benchmark::RegisterBenchmark("sweep_samples", sample_sweep);
  for (const int phi : {64, 128, 192, 256, 384, 512, 768, 1024}) {
    samples->Args({3 * phi, phi});
  }
  samples->ArgNames({"theta", "phi"})
      ->Unit(benchmark::kMicrosecond)
      ->ComputeStatistics("min", least);
  auto* sizes = benchmark::RegisterBenchmark("sweep_size", size_sweep);
  for (const auto& [width, height] : std::array<std::array<int, 2>, 7>{
           {{40, 12}, {80, 24}, {120, 36}, {160, 48}, {200, 60}, {300, 100}, {400, 150}}}) {
    sizes->Args({width, height});
  }
  sizes->ArgNames({"w", "h"})->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", least);
}

}  // namespace
}  // namespace donut::bench

int main(int argc, char** argv) {
  const bool check_only = argc > 1 && std::strcmp(argv[1], "--check-only") == 0;
  if (!donut::bench::check_baseline_agrees()) {
    std::fprintf(stderr, "the baseline draws a different picture: the comparison is not fair\n");
    return 1;
  }
  if (check_only) {
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 2;
  }
  donut::bench::register_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
