// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace donut {

// A picture in 8-bit RGB, row by row from the top, three bytes a pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

// `image` as the bytes of a PNG file (8-bit RGB, not interlaced), made by libpng; empty when
// libpng fails (it says nothing then: it is out of memory, or the image is empty).
std::string encode_png(const RgbImage& image);

}  // namespace donut
