// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace donut {

// Colours for the picture by brightness, dimmest first, made for a dark background. Each palette
// is a few anchor colours, interpolated in OKLCh (Ottosson's OKLab in polar form: lightness,
// chroma, hue) so that lightness rises strictly, hue and chroma change smoothly, and the steps
// between neighbours are perceptually equal; from that path come its three depths: 24-bit
// colours, xterm's 256-colour numbers (16-255, the colour cube and the gray ramp) and, for
// 8-colour terminals, colours 0-7 drawn dim, normal or bold, each the nearest perceptual match
// to the path with lightness still rising. The first palette, "off", has none: the terminal's
// own colours. One, "ansi", has no anchors: it is the terminal's own 16 colours (1-15, dimmest
// first as xterm's defaults are), so that it follows the user's colour scheme; it is drawn by
// those colour numbers at every depth (see shown_depth), and its 24-bit colours are xterm's
// defaults, for pictures.
enum class Intensity { Dim, Normal, Bold };

struct PaletteColour8 {
  short colour;
  Intensity intensity;
};

struct ColourPalette {
  std::string_view name;
  std::vector<int> anchors;  // 0xRRGGBB, dimmest first
  std::vector<int> colours24;
  std::vector<short> colours256;
  std::vector<PaletteColour8> colours8;
  bool terminal_colours = false;  // colours256 are the terminal's own 0-15, never 24-bit
};

// A colour in OKLab: lightness 0 (black) to 1 (white), a (green to red), b (blue to yellow).
struct OkLab {
  double lightness = 0.0;
  double a = 0.0;
  double b = 0.0;
};

// 0xRRGGBB (sRGB) in OKLab, and back (rounded to the nearest colour, clamped to the gamut).
OkLab oklab_of(int rgb);
int rgb_of(const OkLab& colour);
// The luminance (linear light, 0 to 1; Rec. 709's weights) of 0xRRGGBB.
double luminance_of(int rgb);
// The perceptual difference of two colours (deltaE in OKLab: the Euclidean distance).
double oklab_distance(const OkLab& one, const OkLab& other);
// Chroma and hue (radians, -pi to pi) of an OKLab colour.
double chroma_of(const OkLab& colour);
double hue_of(const OkLab& colour);

const std::vector<ColourPalette>& colour_palettes();
inline constexpr std::size_t kPaletteOff = 0;  // the first palette: no colours

// A palette made from `anchors` (0xRRGGBB, at least 2, dimmest first) as the built-in ones are.
ColourPalette custom_palette(std::string_view name, std::vector<int> anchors);
// Puts a palette "mine" made from `anchors` at the end of colour_palettes() (in place of the
// one put there before) and returns its index: the config file's `palette = [...]`.
std::size_t use_custom_palette(std::vector<int> anchors);
inline constexpr std::string_view kCustomPalette = "mine";

// The palette called `name` ("grey" is gray), or colour_palettes().size() when there is none.
std::size_t find_palette(std::string_view name);

// xterm's colour `index` (16 to 255) as 0xRRGGBB, for terminals that take direct colours:
// 16-231 a 6x6x6 cube, 232-255 a gray ramp.
int xterm_rgb(short index);
// What an 8-colour terminal shows for colour 0-7 at an intensity, as 0xRRGGBB: xterm's default
// colours, bold as the bright ones and dim as half the normal.
int eight_colour_rgb(const PaletteColour8& colour);

// What a terminal takes: 8 colours, 256 numbered ones, or any 24-bit colour.
enum class ColourDepth { Eight, Indexed, Direct };

// 24-bit colour where the environment announces it: COLORTERM=truecolor or 24bit, as terminals
// set it (also under TERM=xterm-256color, whose terminfo says 256).
bool announces_direct_colour(const char* colorterm);

inline constexpr std::size_t kDirectLevels = 32;

// One colour of a palette at a depth: a colour 0-7 with its intensity, an xterm number, or
// 0xRRGGBB.
struct PaletteColour {
  int value = 0;
  Intensity intensity = Intensity::Normal;
};

// The depth `palette` is drawn at on a terminal of `depth`: the terminal's own colours are
// numbers, never 24-bit ones.
ColourDepth shown_depth(const ColourPalette& palette, ColourDepth depth);

// A palette's colours at `depth`, dimmest first.
std::vector<PaletteColour> palette_colours(const ColourPalette& palette, ColourDepth depth);

// `most` of `colours`, picked evenly from the dimmest to the brightest (a terminal with few
// colour pairs); all of them when there are no more than that.
std::vector<PaletteColour> evenly_picked(const std::vector<PaletteColour>& colours,
                                         std::size_t most);

// Which of `levels` colours a cell of brightness `shade` (0 to 255) takes.
inline std::size_t palette_level(std::uint8_t shade, std::size_t levels) {
  return levels == 0 ? 0 : shade * levels / 256;
}

// The SGR parameters that draw `colour` as the foreground (or the background), as in
// "\x1b[" + parameters + "m": 31;1, 38;5;208 or 38;2;255;135;0.
void append_sgr(const PaletteColour& colour, ColourDepth depth, bool background, std::string& out);

}  // namespace donut
