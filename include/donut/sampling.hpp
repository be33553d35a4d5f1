#pragma once

#include <cstdint>

#include "donut/projection.hpp"
#include "donut/torus.hpp"

namespace donut {

// Neighbouring samples land at most this many pixels apart, which leaves no holes (tested
// against ray casting from 20x6 to 400x150).
inline constexpr double kMaxSampleSpacingPixels = 0.5;
// Frame time grows with the sample count; beyond this a frame takes too long to be worth it.
inline constexpr std::int64_t kMaxSamples = 16'000'000;
inline constexpr int kMaxSamplesPerCircle = 100'000;

// The fewest samples that cover the torus as `mapping` draws it without holes.
SampleCounts automatic_sample_counts(double major_radius, const ScreenMapping& mapping);

// Scales both counts by a linear density, keeping at least a few samples each way and at most
// kMaxSamples in all.
SampleCounts scaled_counts(SampleCounts base, double density);

}  // namespace donut
