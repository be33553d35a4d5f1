// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "donut/scene/projection.hpp"
#include "donut/surface/surface_grid.hpp"
#include "donut/surface/torus.hpp"

namespace donut {

// Neighbouring samples land at most this many pixels apart where the torus is nearest. Tests
// against ray casting from 20x6 to 400x150 find no holes up to 0.7 and the first at 0.8.
inline constexpr double kMaxSampleSpacingPixels = 0.6;
// Frame time grows with the sample count: this many take about 3.5 ms on the README's machine,
// which keeps the keys responsive at any density. Modes with several pixels a cell may take more
// (render_mode.hpp): 12 million, about 10 ms.
inline constexpr std::int64_t kMaxSamples = 4'000'000;
inline constexpr int kMaxSamplesPerCircle = 100'000;
// The other shapes keep every sample's point and normal (48 bytes): at most this many, so that a
// huge terminal costs them at most about 100 MB (the torus keeps rings and circles instead).
inline constexpr std::int64_t kMaxGridSamples = 1'500'000;

// The fewest samples that cover the torus as `mapping` draws it without holes.
SampleCounts automatic_sample_counts(double major_radius, const ScreenMapping& mapping);
// The same for any surface's grid, from its extent: each way, its longest grid line's length in
// pixels over kMaxSampleSpacingPixels (theta the u count, phi the v count).
SampleCounts automatic_grid_counts(const SurfaceExtent& extent, const ScreenMapping& mapping);

// The largest density `base` can take within `max_samples` and kMaxSamplesPerCircle.
double max_density(SampleCounts base, std::int64_t max_samples = kMaxSamples);

// Scales both counts by a linear density, keeping at least a few samples each way and at most
// `max_samples` in all.
SampleCounts scaled_counts(SampleCounts base, double density,
                           std::int64_t max_samples = kMaxSamples);

}  // namespace donut
