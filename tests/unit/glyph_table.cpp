// SPDX-License-Identifier: MIT
// Prints every pixel pattern of the block and braille modes with the code point it is drawn as,
// one "MODE WIDE TALL PATTERN HEX" line each, for glyph_names.py to check against Unicode.

#include <cstdio>

#include "donut/frame/composers.hpp"

int main() {
  struct Table {
    const char* mode;
    int wide, tall;
    char32_t (*glyph)(unsigned);
  };
  for (const Table& table :
       {Table{"half", 1, 2, donut::half_glyph}, Table{"quadrant", 2, 2, donut::quadrant_glyph},
        Table{"sextant", 2, 3, donut::sextant_glyph},
        Table{"braille", 2, 4, donut::braille_glyph}}) {
    const unsigned patterns = 1U << static_cast<unsigned>(table.wide * table.tall);
    for (unsigned pattern = 0; pattern < patterns; ++pattern) {
      std::printf("%s %d %d %u %X\n", table.mode, table.wide, table.tall, pattern,
                  static_cast<unsigned>(table.glyph(pattern)));
    }
  }
}
