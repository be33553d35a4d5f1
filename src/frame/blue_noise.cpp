// SPDX-License-Identifier: MIT
#include "donut/frame/blue_noise.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

namespace donut {
namespace {

constexpr int kSize = kBlueNoiseSize;
constexpr std::size_t kPixels = static_cast<std::size_t>(kSize) * kSize;
// The Gaussian that measures how crowded a pixel's neighbourhood is (sigma 1.5, as Ulichney),
// cut off where it has fallen below 1/10000 of its peak.
constexpr double kSigma = 1.5;
constexpr int kReach = 7;
// About a tenth of the pixels start as the first, randomly placed, pattern.
constexpr std::size_t kStartingPixels = kPixels / 10;

using Ranks = std::array<std::uint16_t, kPixels>;

// The pattern being built, and each pixel's energy: the sum of the kernel over its neighbours
// that are in the pattern (the plane wraps around). The energies are integers (the kernel
// scaled and rounded), so that ties, and so the map, are the same on every machine.
class Pattern {
 public:
  Pattern() {
    for (int dy = -kReach; dy <= kReach; ++dy) {
      for (int dx = -kReach; dx <= kReach; ++dx) {
        const int at = (dy + kReach) * kSide + dx + kReach;
        kernel_[static_cast<std::size_t>(at)] = static_cast<std::int32_t>(
            std::lround(65536.0 * std::exp(-(dx * dx + dy * dy) / (2 * kSigma * kSigma))));
      }
    }
  }

  bool has(std::size_t pixel) const { return in_[pixel]; }
  void set(std::size_t pixel, bool in) {
    if (in_[pixel] != in) {
      in_[pixel] = in;
      spread(pixel, in ? 1 : -1);
    }
  }

  // The pixel in the pattern with the most energy (the tightest cluster), or out of it with the
  // least (the largest void); the first such in row-major order.
  std::size_t tightest_cluster() const { return extreme(true); }
  std::size_t largest_void() const { return extreme(false); }

 private:
  static constexpr int kSide = 2 * kReach + 1;

  void spread(std::size_t pixel, int sign) {
    const int x = static_cast<int>(pixel % kSize);
    const int y = static_cast<int>(pixel / kSize);
    for (int dy = -kReach; dy <= kReach; ++dy) {
      const int row = (y + dy + kSize) % kSize;
      for (int dx = -kReach; dx <= kReach; ++dx) {
        const int column = (x + dx + kSize) % kSize;
        const int at = row * kSize + column;
        const int from = (dy + kReach) * kSide + dx + kReach;
        energy_[static_cast<std::size_t>(at)] += sign * kernel_[static_cast<std::size_t>(from)];
      }
    }
  }

  std::size_t extreme(bool in) const {
    std::size_t best = kPixels;
    for (std::size_t pixel = 0; pixel < kPixels; ++pixel) {
      if (in_[pixel] == in && (best == kPixels || (in ? energy_[pixel] > energy_[best]
                                                      : energy_[pixel] < energy_[best]))) {
        best = pixel;
      }
    }
    return best;
  }

  std::array<std::int32_t, static_cast<std::size_t>(kSide* kSide)> kernel_{};
  std::array<std::int32_t, kPixels> energy_{};
  std::array<bool, kPixels> in_{};
};

// Step 0: a random pattern of kStartingPixels, its clusters moved into its voids until the
// pixel taken out of the tightest cluster is the one that fills the largest void.
void spread_evenly(Pattern& pattern) {
  std::mt19937 random(20261222U);  // fixed: the same map every run
  for (std::size_t placed = 0; placed < kStartingPixels;) {
    const std::size_t pixel = random() % kPixels;
    if (!pattern.has(pixel)) {
      pattern.set(pixel, true);
      ++placed;
    }
  }
  for (;;) {
    const std::size_t cluster = pattern.tightest_cluster();
    pattern.set(cluster, false);
    const std::size_t gap = pattern.largest_void();
    pattern.set(gap, true);
    if (gap == cluster) {
      return;
    }
  }
}

Ranks void_and_cluster() {
  Ranks ranks{};
  Pattern start;
  spread_evenly(start);
  // Step 1: the starting pixels ranked by taking out the tightest cluster, last rank first.
  Pattern fewer = start;
  for (std::size_t rank = kStartingPixels; rank-- > 0;) {
    const std::size_t cluster = fewer.tightest_cluster();
    fewer.set(cluster, false);
    ranks[cluster] = static_cast<std::uint16_t>(rank);
  }
  // Steps 2 and 3: the rest ranked by filling the largest void. (With a linear filter, the
  // minority pixels' tightest cluster past half way is this same void.)
  Pattern more = start;
  for (std::size_t rank = kStartingPixels; rank < kPixels; ++rank) {
    const std::size_t gap = more.largest_void();
    more.set(gap, true);
    ranks[gap] = static_cast<std::uint16_t>(rank);
  }
  return ranks;
}

}  // namespace

std::uint16_t blue_noise_rank(int x, int y) {
  static const Ranks ranks = void_and_cluster();
  const auto column = static_cast<std::size_t>(x & (kSize - 1));
  const auto row = static_cast<std::size_t>(y & (kSize - 1));
  return ranks[row * kSize + column];
}

}  // namespace donut
