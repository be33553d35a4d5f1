// SPDX-License-Identifier: MIT
#include "donut/frame/ansi_frame.hpp"

#include <cstdint>

namespace donut {
namespace {

struct Colours {
  std::int16_t foreground = kNoShade;
  std::int16_t background = kNoShade;
  bool reverse = false;  // the glyph in the terminal's background colour on `foreground`
  friend constexpr bool operator==(const Colours&, const Colours&) = default;
};

// A shade's level in `levels` colours at (x, y) (`layer` 1 for the background), or kNoShade (for
// kNoShade and kReversed).
std::int16_t level_of(std::int16_t shade, std::size_t levels, const LevelDither& dither, int x,
                      int y, int layer) {
  if (shade < 0) {
    return kNoShade;
  }
  const auto byte = static_cast<std::uint8_t>(shade);
  return static_cast<std::int16_t>(dither.empty() ? palette_level(byte, levels)
                                                  : dither.level(byte, x, y, layer));
}

}  // namespace

std::string to_ansi(const CellFrame& frame, const std::vector<PaletteColour>& colours,
                    ColourDepth depth, const LevelDither& dither) {
  std::string text;
  const std::size_t levels = colours.size();
  for (int y = 0; y < frame.height(); ++y) {
    Colours current;
    const Cell* cells = frame.row(y);
    for (int x = 0; x < frame.width(); ++x) {
      const Cell& cell = cells[x];
      const bool blank = cell.glyph == U' ' && cell.background == kNoShade;
      Colours wanted;
      if (!blank && levels > 0) {
        wanted = {level_of(cell.foreground, levels, dither, x, y, 0),
                  level_of(cell.background, levels, dither, x, y, 1)};
        // A glyph in the terminal's own background colour (see Cell): reverse video, the
        // background's colour as the foreground.
        if (cell.foreground == kNoShade && cell.glyph != U' ') {
          wanted = {wanted.background, kNoShade, wanted.background != kNoShade};
        }
      }
      if (wanted != current) {
        text += "\x1b[0";  // from scratch: nothing of the last cell's colours is left over
        if (wanted.reverse) {
          text += ";7";
        }
        for (const auto& [level, background] :
             {std::pair{wanted.foreground, false}, std::pair{wanted.background, true}}) {
          if (level != kNoShade) {
            text += ';';
            append_sgr(colours[static_cast<std::size_t>(level)], depth, background, text);
          }
        }
        text += 'm';
        current = wanted;
      }
      append_utf8(cell.glyph, text);
    }
    if (current != Colours{}) {
      text += "\x1b[0m";
    }
    text += '\n';
  }
  return text;
}

std::string to_ansi(const CellFrame& frame, std::size_t palette, ColourDepth depth) {
  const ColourDepth shown = shown_depth(colour_palettes()[palette], depth);
  const std::vector<PaletteColour> colours = palette_colours(colour_palettes()[palette], shown);
  return to_ansi(frame, colours, shown, dither_for(palette, colours, shown));
}

}  // namespace donut
