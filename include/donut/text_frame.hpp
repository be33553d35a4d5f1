#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "donut/ramp.hpp"
#include "donut/raster.hpp"

namespace donut {

// A picture in terminal cells: one UTF-8 string per row, one glyph per cell, blank where empty,
// and each cell's brightness (0 to 255), for colour.
struct TextFrame {
  int width = 0;
  int height = 0;
  std::vector<std::string> rows;
  std::vector<std::uint8_t> shades;  // row by row; 0 where blank

  std::uint8_t shade(int x, int y) const {
    return shades[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }

  std::string to_string() const;  // rows joined by newlines, one after the last
};

// One pixel per cell: the ramp picks each covered pixel's glyph by its illumination. Reuses the
// frame's storage, so it does not allocate once warmed up.
void compose_text(const Raster& raster, const LuminanceRamp& ramp, TextFrame& frame);

}  // namespace donut
