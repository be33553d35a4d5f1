// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "donut/options/options.hpp"

namespace donut {

struct TerminalSize {
  int columns = 0;
  int rows = 0;

  friend constexpr bool operator==(const TerminalSize&, const TerminalSize&) = default;
};

// The most cells of a terminal the interactive view uses: curses keeps three screens of its own
// at the size it is told (about 84 bytes a cell), the picture a frame, its copy on the screen and
// a raster of up to 8 pixels a cell (about 80 bytes a cell more). 250 000 cells keep all of it
// near 45 MB whatever size a terminal claims (a claimed 3000x3000 made curses alone take 760 MB).
inline constexpr std::int64_t kMaxScreenCells = 250'000;

// The part of a terminal of `claimed` size that is drawn in, from its top-left corner (the rest
// stays blank): all of it up to kMaxFrameSide each way and kMaxScreenCells in all; a larger
// terminal's part shrunk to fit, keeping its shape.
inline TerminalSize drawn_size(TerminalSize claimed) {
  TerminalSize size{std::clamp(claimed.columns, 0, kMaxFrameSide),
                    std::clamp(claimed.rows, 0, kMaxFrameSide)};
  const auto cells = [&] { return std::int64_t{size.columns} * size.rows; };
  if (cells() <= kMaxScreenCells) {
    return size;
  }
  const double scale =
      std::sqrt(static_cast<double>(kMaxScreenCells) / static_cast<double>(cells()));
  size.columns = std::max(1, static_cast<int>(size.columns * scale));
  size.rows = std::max(1, static_cast<int>(size.rows * scale));
  while (cells() > kMaxScreenCells) {  // what rounding left over
    (size.columns > size.rows ? size.columns : size.rows) -= 1;
  }
  return size;
}

// "80x24": columns by rows, as --size takes them.
inline std::string size_text(TerminalSize size) {
  return std::to_string(size.columns) + "x" + std::to_string(size.rows);
}

}  // namespace donut
