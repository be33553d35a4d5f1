// SPDX-License-Identifier: MIT
#include "donut/render/raster.hpp"

#include <algorithm>

namespace donut {

Raster::Raster(RasterGeometry geometry) {
  resize(geometry);
}

void Raster::resize(RasterGeometry geometry) {
  geometry_ = geometry;
  const auto pixels = static_cast<std::size_t>(std::max(0, geometry.width)) *
                      static_cast<std::size_t>(std::max(0, geometry.height));
  depth_.assign(pixels + 1, kEmpty);
  illumination_.assign(pixels + 1, 0.0F);
}

void Raster::clear() {
  std::fill(depth_.begin(), depth_.end(), kEmpty);
}

}  // namespace donut
