// SPDX-License-Identifier: MIT
#include "donut/frame/cell_frame.hpp"

#include <algorithm>

namespace donut {

void CellFrame::resize(int width, int height) {
  width_ = std::max(0, width);
  height_ = std::max(0, height);
  cells_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
}

std::string CellFrame::to_text() const {
  std::string text;
  text.reserve(cells_.size() + static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y) {
    const Cell* cells = row(y);
    for (int x = 0; x < width_; ++x) {
      append_utf8(cells[x].glyph, text);
    }
    text += '\n';
  }
  return text;
}

void append_utf8(char32_t code, std::string& out) {
  const auto byte = [&out](char32_t value) { out += static_cast<char>(value); };
  if (code < 0x80) {
    byte(code);
  } else if (code < 0x800) {
    byte(0xC0 | (code >> 6));
    byte(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    byte(0xE0 | (code >> 12));
    byte(0x80 | ((code >> 6) & 0x3F));
    byte(0x80 | (code & 0x3F));
  } else {
    byte(0xF0 | (code >> 18));
    byte(0x80 | ((code >> 12) & 0x3F));
    byte(0x80 | ((code >> 6) & 0x3F));
    byte(0x80 | (code & 0x3F));
  }
}

}  // namespace donut
