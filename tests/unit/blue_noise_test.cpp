// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numeric>
#include <random>
#include <vector>

#include "donut/frame/blue_noise.hpp"
#include "donut/frame/composers.hpp"

namespace donut {
namespace {

constexpr int kSize = kBlueNoiseSize;
constexpr int kPixels = kSize * kSize;

std::vector<double> blue_noise_map() {
  std::vector<double> map;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      map.push_back(blue_noise_rank(x, y));
    }
  }
  return map;
}

// The share of a kSize x kSize picture's power (its mean taken out) at low frequencies: within
// a radius of kSize / 8 of the origin in the discrete Fourier transform, the origin left out.
double low_frequency_share(const std::vector<double>& picture) {
  const double mean =
      std::accumulate(picture.begin(), picture.end(), 0.0) / static_cast<double>(picture.size());
  std::vector<std::complex<double>> rows(picture.size());
  const double turn = 2.0 * std::acos(-1.0) / kSize;
  // The transform one axis at a time: rows, then columns.
  for (int y = 0; y < kSize; ++y) {
    for (int u = 0; u < kSize; ++u) {
      std::complex<double> sum;
      for (int x = 0; x < kSize; ++x) {
        sum += (picture[static_cast<std::size_t>(y * kSize + x)] - mean) *
               std::polar(1.0, -turn * u * x);
      }
      rows[static_cast<std::size_t>(y * kSize + u)] = sum;
    }
  }
  double low = 0.0;
  double total = 0.0;
  for (int u = 0; u < kSize; ++u) {
    for (int v = 0; v < kSize; ++v) {
      std::complex<double> sum;
      for (int y = 0; y < kSize; ++y) {
        sum += rows[static_cast<std::size_t>(y * kSize + u)] * std::polar(1.0, -turn * v * y);
      }
      const int fu = std::min(u, kSize - u);
      const int fv = std::min(v, kSize - v);
      const double power = std::norm(sum);
      total += power;
      low += fu * fu + fv * fv <= (kSize / 8) * (kSize / 8) ? power : 0.0;
    }
  }
  return low / total;
}

// The pixels drawn at a share of `on` sixteenths: 1 where the rank is below it.
std::vector<double> thresholded(const std::vector<double>& map, int sixteenths) {
  std::vector<double> pattern;
  for (const double rank : map) {
    pattern.push_back(rank < sixteenths * kPixels / 16 ? 1.0 : 0.0);
  }
  return pattern;
}

TEST(BlueNoise, IsAPermutationOfTheRanks) {
  std::vector<int> seen(kPixels, 0);
  for (const double rank : blue_noise_map()) {
    ASSERT_LT(rank, kPixels);
    ++seen[static_cast<std::size_t>(rank)];
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int times) { return times == 1; }));
}

TEST(BlueNoise, TilesThePlane) {
  for (int y = -3; y < 3; ++y) {
    for (int x = -3; x < 3; ++x) {
      EXPECT_EQ(blue_noise_rank(x, y), blue_noise_rank(x + kSize, y - 2 * kSize));
    }
  }
}

TEST(BlueNoise, HasLittleLowFrequencyPowerBesideWhiteNoise) {
  // White noise: the same ranks shuffled. Its power is spread evenly over the frequencies, about
  // 5% of it in the low disc; blue noise has almost none there, in the map and in the pattern of
  // every share of pixels drawn.
  std::vector<double> white = blue_noise_map();
  std::mt19937 random(7U);
  std::shuffle(white.begin(), white.end(), random);
  const double white_share = low_frequency_share(white);
  EXPECT_GT(white_share, 0.03);
  const std::vector<double> map = blue_noise_map();
  EXPECT_LT(low_frequency_share(map), white_share / 10) << "the map";
  for (const int sixteenths : {1, 4, 8, 12}) {
    EXPECT_LT(low_frequency_share(thresholded(map, sixteenths)),
              low_frequency_share(thresholded(white, sixteenths)) / 4)
        << sixteenths << "/16 of the pixels";
  }
}

TEST(BlueNoise, AFlatShadeDrawsItsShareOfThePixelsInEveryPatch) {
  // Over the whole map the share is exact; in every 16x16 patch it is close, as the grain is fine.
  for (const int shade : {0, 30, 64, 120, 128, 200, 250, 255}) {
    const double wanted = (16.0 + shade * 240 / 255) / 256.0;
    int on = 0;
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        on += dithered_on(x, y, static_cast<std::uint8_t>(shade)) ? 1 : 0;
      }
    }
    EXPECT_NEAR(static_cast<double>(on) / kPixels, wanted, 1.0 / kPixels) << "shade " << shade;
    for (int top = 0; top < kSize; top += 16) {
      for (int left = 0; left < kSize; left += 16) {
        int patch = 0;
        for (int y = top; y < top + 16; ++y) {
          for (int x = left; x < left + 16; ++x) {
            patch += dithered_on(x, y, static_cast<std::uint8_t>(shade)) ? 1 : 0;
          }
        }
        EXPECT_NEAR(patch / 256.0, wanted, 0.03)
            << "shade " << shade << " at " << left << "," << top;
      }
    }
  }
}

}  // namespace
}  // namespace donut
