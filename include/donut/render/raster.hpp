// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "donut/scene/projection.hpp"

namespace donut {

// What the rasterizer produces: per pixel the depth of the nearest surface point and its
// illumination (the cosine between the surface normal and the light, in [-1, 1]).
// It knows nothing about terminal cells or glyphs.
class Raster {
 public:
  static constexpr float kEmpty = std::numeric_limits<float>::infinity();

  explicit Raster(RasterGeometry geometry = {});

  void resize(RasterGeometry geometry);
  void clear();

  RasterGeometry geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(geometry_.width) +
           static_cast<std::size_t>(x);
  }
  bool covered(int x, int y) const { return depth_[index(x, y)] != kEmpty; }
  float depth(int x, int y) const { return depth_[index(x, y)]; }
  float illumination(int x, int y) const { return illumination_[index(x, y)]; }

  // For the rasterizer's inner loop: the arrays, and a spare pixel past the end that takes the
  // samples that land nowhere, so that the depth test needs no branch.
  float* depth_data() { return depth_.data(); }
  float* illumination_data() { return illumination_.data(); }
  const float* depth_data() const { return depth_.data(); }
  const float* illumination_data() const { return illumination_.data(); }
  std::size_t spare_pixel() const { return depth_.size() - 1; }

  // Keeps the sample if it is nearer than what the pixel holds.
  void plot(std::size_t pixel, float depth, float illumination) {
    if (depth < depth_[pixel]) {
      depth_[pixel] = depth;
      illumination_[pixel] = illumination;
    }
  }

 private:
  RasterGeometry geometry_;
  std::vector<float> depth_;
  std::vector<float> illumination_;
};

}  // namespace donut
