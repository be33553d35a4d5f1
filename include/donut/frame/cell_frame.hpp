// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace donut {

inline constexpr std::int16_t kNoShade = -1;
// A monochrome cell's background kReversed: its block glyph is drawn as the complement pattern in
// reverse video (see reversed_block in composers.hpp), so that the cell's top pixel row, which a
// font's block glyphs may leave out, shows the foreground. Text (--dump) keeps the glyph itself.
inline constexpr std::int16_t kReversed = -2;

// One terminal cell of a finished picture: a glyph, the lightness (0 to 255, see tone.hpp) of the
// pixels it draws and of the rest of the cell behind them. kNoShade: plain, or the terminal's own
// background; a glyph with no foreground shade on a background shade is drawn in the terminal's own
// background colour (reverse video), as the colour block modes draw a cell's uncovered pixels.
struct Cell {
  char32_t glyph = U' ';
  std::int16_t foreground = kNoShade;
  std::int16_t background = kNoShade;

  friend constexpr bool operator==(const Cell&, const Cell&) = default;
};

// What a composer makes of a raster and what the view, --dump and snapshots show: a grid of cells,
// row by row. Resizing keeps the storage, so a frame does not allocate once warmed up.
class CellFrame {
 public:
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  Cell& at(int x, int y) { return cells_[index(x, y)]; }
  const Cell& at(int x, int y) const { return cells_[index(x, y)]; }
  const Cell* row(int y) const { return cells_.data() + index(0, y); }
  Cell* cells() { return cells_.data(); }

  // The glyphs as UTF-8: `height` lines of `width` cells, each ending in a newline.
  std::string to_text() const;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<Cell> cells_;
};

// Appends `code` (a Unicode scalar value) to `out` in UTF-8.
void append_utf8(char32_t code, std::string& out);

}  // namespace donut
