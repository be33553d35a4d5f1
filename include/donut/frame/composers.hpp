// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "donut/frame/cell_frame.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/render/raster.hpp"

namespace donut {

// How a composer chooses cells: the ramp for text mode's glyphs, and whether the frame will be
// shown in colour. With colour, shades carry the brightness; without, the block and braille
// composers dither it into the shape. Without `backgrounds` (8-colour terminals, whose
// background colours cannot be dimmed or brightened) no cell takes a background colour.
struct CompositionStyle {
  const LuminanceRamp* ramp = nullptr;
  bool colour = false;
  bool backgrounds = true;
};

// Composers: a raster in, cells out. Each keeps the frame's storage, so it does not allocate once
// warmed up. The raster is the cells times the mode's pixels (see render_mode.hpp); a cell with
// no surface in it stays blank, with the terminal's own background.

// One pixel per cell: the ramp's glyph for its intensity, its perceived lightness as the shade.
void compose_text(const Raster& raster, const CompositionStyle& style, CellFrame& frame);
// 1x2, 2x2, 2x3 pixels per cell in block elements; 2x4 in braille dots.
void compose_half(const Raster& raster, const CompositionStyle& style, CellFrame& frame);
void compose_quadrant(const Raster& raster, const CompositionStyle& style, CellFrame& frame);
void compose_sextant(const Raster& raster, const CompositionStyle& style, CellFrame& frame);
void compose_braille(const Raster& raster, const CompositionStyle& style, CellFrame& frame);

// The ordered dither: whether a covered pixel at raster position (x, y) with this shade (its
// perceived lightness, perceived_shade() in tone.hpp) is drawn. The blue-noise map
// (blue_noise.hpp), fixed to the screen so that the grain stays put as the donut turns; even an
// unlit surface keeps one pixel in sixteen, so its shape shows.
bool dithered_on(int x, int y, std::uint8_t shade);

// The code point for a pattern of pixels in a cell: bit r * wide + c is the pixel in row r
// (from the top) and column c (from the left).
char32_t half_glyph(unsigned pattern);      // 1x2: 2 bits
char32_t quadrant_glyph(unsigned pattern);  // 2x2: 4 bits
char32_t sextant_glyph(unsigned pattern);   // 2x3: 6 bits
char32_t braille_glyph(unsigned pattern);   // 2x4: 8 bits

// The block glyph (half, quadrant or sextant) that draws the other pixels of the cell: what a
// kReversed cell shows in reverse video. Other glyphs come back as they are.
char32_t reversed_block(char32_t glyph);

}  // namespace donut
