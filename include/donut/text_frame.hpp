#pragma once

#include <string>
#include <vector>

#include "donut/ramp.hpp"
#include "donut/raster.hpp"

namespace donut {

// A picture in terminal cells: one UTF-8 string per row, one glyph per cell, blank where empty.
struct TextFrame {
  int width = 0;
  int height = 0;
  std::vector<std::string> rows;

  std::string to_string() const;  // rows joined by newlines, one after the last
};

// One pixel per cell: the ramp picks each covered pixel's glyph by its illumination. Reuses the
// frame's storage, so it does not allocate once warmed up.
void compose_text(const Raster& raster, const LuminanceRamp& ramp, TextFrame& frame);

}  // namespace donut
