// SPDX-License-Identifier: MIT
#include "donut/colour/tone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace donut {
namespace {

// The lightness that full diffuse light (intensity 1) reaches: the rest, up to 1, is the
// highlight's.
constexpr double kDiffuseTop = 0.9;
// How the lightness follows the angle to the light: below 1 lifts the dim side, as the eye's
// response does.
constexpr double kAngleResponse = 0.7;

// Intensities 0 to kBrightest in steps fine enough that neighbours give the same shade or the
// next one.
constexpr std::size_t kIntensitySteps = std::size_t{1} << 14;
// Luminance codes are looked up by their top 14 bits.
constexpr int kShadeShift = 2;
constexpr std::size_t kLuminanceSteps = (std::size_t{kLuminanceCodeTop} >> kShadeShift) + 1;

// The lightness an intensity is shown at.
double tone_lightness(double intensity) {
  const double clamped = std::clamp(intensity, 0.0, static_cast<double>(kBrightest));
  if (clamped <= 1.0) {
    const double angle_lit = 1.0 - std::acos(clamped) / (std::numbers::pi / 2.0);
    return kDiffuseTop * std::pow(angle_lit, kAngleResponse);
  }
  // A highlight above full light rises on to 1, evenly in the intensity's cube root.
  const double above =
      (std::cbrt(clamped) - 1.0) / (std::cbrt(static_cast<double>(kBrightest)) - 1.0);
  return kDiffuseTop + (1.0 - kDiffuseTop) * above;
}

}  // namespace

double displayed_luminance(double intensity) {
  const double lightness = tone_lightness(intensity);
  return lightness * lightness * lightness;  // lightness_of_luminance() undone
}

double lightness_of_luminance(double luminance) {
  return std::cbrt(std::clamp(luminance, 0.0, 1.0));
}

std::uint16_t luminance_code(float intensity) {
  static const std::array<std::uint16_t, kIntensitySteps> table = [] {
    std::array<std::uint16_t, kIntensitySteps> codes{};
    for (std::size_t i = 0; i < kIntensitySteps; ++i) {
      const double at = static_cast<double>(i) / static_cast<double>(kIntensitySteps - 1) *
                        static_cast<double>(kBrightest);
      codes[i] =
          static_cast<std::uint16_t>(std::lround(displayed_luminance(at) * kLuminanceCodeTop));
    }
    return codes;
  }();
  if (!(intensity > 0.0F)) {
    return 0;  // unlit, or not a number
  }
  constexpr auto kTopStep = static_cast<float>(kIntensitySteps - 1);
  const float step = std::min(intensity / kBrightest, 1.0F) * kTopStep;
  return table[static_cast<std::size_t>(std::lround(step))];
}

std::uint8_t shade_of_luminance(std::uint16_t code) {
  static const std::array<std::uint8_t, kLuminanceSteps> table = [] {
    std::array<std::uint8_t, kLuminanceSteps> shades{};
    for (std::size_t i = 0; i < kLuminanceSteps; ++i) {
      const double luminance = static_cast<double>(i) / static_cast<double>(kLuminanceSteps - 1);
      shades[i] = static_cast<std::uint8_t>(std::lround(255.0 * lightness_of_luminance(luminance)));
    }
    return shades;
  }();
  return table[code >> kShadeShift];
}

}  // namespace donut
