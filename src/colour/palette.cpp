// SPDX-License-Identifier: MIT
#include "donut/colour/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <utility>

namespace donut {
namespace {

// How much more chroma counts than lightness in choosing among 8 colours: a gray start would
// otherwise take dim red, the nearest in lightness.
constexpr double kEightChromaWeight = 6.0;
constexpr short kWhite = 7;
constexpr double kGrayChroma = 0.01;  // less than this has no hue worth keeping

int channel(int rgb, int shift) {
  return rgb >> shift & 0xFF;
}

// sRGB's transfer function, a channel 0 to 1 each way.
double linear_of(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}
double encoded_of(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

struct LinearRgb {
  double red = 0.0;
  double green = 0.0;
  double blue = 0.0;
};

// Ottosson's OKLab (2020): linear sRGB to cone responses, their cube roots, then to L, a, b.
OkLab oklab_of_linear(const LinearRgb& rgb) {
  const double l =
      std::cbrt(0.4122214708 * rgb.red + 0.5363325363 * rgb.green + 0.0514459929 * rgb.blue);
  const double m =
      std::cbrt(0.2119034982 * rgb.red + 0.6806995451 * rgb.green + 0.1073969566 * rgb.blue);
  const double s =
      std::cbrt(0.0883024619 * rgb.red + 0.2817188376 * rgb.green + 0.6299787005 * rgb.blue);
  return {0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
          1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
          0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s};
}

LinearRgb linear_of_oklab(const OkLab& colour) {
  const double l =
      std::pow(colour.lightness + 0.3963377774 * colour.a + 0.2158037573 * colour.b, 3);
  const double m =
      std::pow(colour.lightness - 0.1055613458 * colour.a - 0.0638541728 * colour.b, 3);
  const double s =
      std::pow(colour.lightness - 0.0894841775 * colour.a - 1.2914855480 * colour.b, 3);
  return {4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
          -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
          -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s};
}

bool in_gamut(const OkLab& colour) {
  constexpr double kSlack = 1e-9;
  const LinearRgb rgb = linear_of_oklab(colour);
  return std::min({rgb.red, rgb.green, rgb.blue}) >= -kSlack &&
         std::max({rgb.red, rgb.green, rgb.blue}) <= 1.0 + kSlack;
}

// The colour of this lightness, chroma and hue, its chroma cut back (hue and lightness kept)
// until sRGB can show it.
OkLab shown_colour(double lightness, double chroma, double hue) {
  const auto at = [&](double c) { return OkLab{lightness, c * std::cos(hue), c * std::sin(hue)}; };
  if (in_gamut(at(chroma))) {
    return at(chroma);
  }
  double inside = 0.0;
  double outside = chroma;
  for (int step = 0; step < 40; ++step) {
    const double middle = (inside + outside) / 2.0;
    (in_gamut(at(middle)) ? inside : outside) = middle;
  }
  return at(inside);
}

// The anchors joined in OKLCh, each stretch an equal part of `samples` + 1 points: lightness
// and chroma linear along a stretch, hue the short way round (a gray anchor takes its
// neighbour's hue).
std::vector<OkLab> path_through(const std::vector<int>& anchors, std::size_t samples) {
  std::vector<OkLab> path;
  const std::size_t stretches = anchors.size() - 1;
  for (std::size_t i = 0; i <= samples; ++i) {
    const double position =
        static_cast<double>(i) / static_cast<double>(samples) * static_cast<double>(stretches);
    const std::size_t from = std::min(static_cast<std::size_t>(position), stretches - 1);
    const double fraction = position - static_cast<double>(from);
    const OkLab start = oklab_of(anchors[from]);
    const OkLab end = oklab_of(anchors[from + 1]);
    constexpr double kGray = 1e-4;
    double start_hue = hue_of(start);
    double end_hue = hue_of(end);
    start_hue = chroma_of(start) < kGray ? end_hue : start_hue;
    end_hue = chroma_of(end) < kGray ? start_hue : end_hue;
    const double turn = std::remainder(end_hue - start_hue, 2.0 * std::numbers::pi);
    path.push_back(shown_colour(start.lightness + fraction * (end.lightness - start.lightness),
                                chroma_of(start) + fraction * (chroma_of(end) - chroma_of(start)),
                                start_hue + fraction * turn));
  }
  return path;
}

// `count` colours along `path` at equal perceptual distances, its ends included.
std::vector<OkLab> evenly_along(const std::vector<OkLab>& path, std::size_t count) {
  std::vector<double> travelled = {0.0};
  for (std::size_t i = 1; i < path.size(); ++i) {
    travelled.push_back(travelled.back() + oklab_distance(path[i - 1], path[i]));
  }
  std::vector<OkLab> picked;
  std::size_t below = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double wanted =
        travelled.back() * static_cast<double>(k) / static_cast<double>(count - 1);
    while (below + 2 < path.size() && travelled[below + 1] < wanted) {
      ++below;
    }
    const double length = travelled[below + 1] - travelled[below];
    const double fraction =
        length > 0.0 ? std::clamp((wanted - travelled[below]) / length, 0.0, 1.0) : 0.0;
    const OkLab& from = path[below];
    const OkLab& to = path[below + 1];
    picked.push_back({from.lightness + fraction * (to.lightness - from.lightness),
                      from.a + fraction * (to.a - from.a), from.b + fraction * (to.b - from.b)});
  }
  return picked;
}

// For each colour of `wanted`, the nearest of `choices` (OKLab distance, chroma weighed
// `chroma_weight` times: few choices should keep the hue before the lightness), skipping any
// that is not lighter than the last one taken: the indexes into `choices`, lightness rising.
std::vector<std::size_t> nearest_rising(const std::vector<OkLab>& wanted,
                                        const std::vector<OkLab>& choices, double chroma_weight) {
  std::vector<std::size_t> taken;
  for (const OkLab& colour : wanted) {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      const double dl = choices[i].lightness - colour.lightness;
      const double da = choices[i].a - colour.a;
      const double db = choices[i].b - colour.b;
      const double distance = dl * dl + chroma_weight * (da * da + db * db);
      if (distance < best_distance) {
        best = i;
        best_distance = distance;
      }
    }
    if (taken.empty() || choices[best].lightness > choices[taken.back()].lightness) {
      taken.push_back(best);
    }
  }
  return taken;
}

// How far apart the hues of two colours are: radians, 0 to pi.
double hue_turn(const OkLab& one, const OkLab& other) {
  return std::abs(std::remainder(hue_of(one) - hue_of(other), 2.0 * std::numbers::pi));
}

// Whether `colour` has a hue within a sixth of a turn of one along `path` (any where either has
// too little colour to have a hue).
bool hue_on_path(const OkLab& colour, const std::vector<OkLab>& path) {
  constexpr double kHued = 0.03;
  bool hued_path = false;
  for (const OkLab& point : path) {
    if (chroma_of(point) < kHued) {
      continue;
    }
    hued_path = true;
    if (hue_turn(colour, point) <= std::numbers::pi / 3.0) {
      return true;
    }
  }
  return !hued_path || chroma_of(colour) < kHued;
}

// The 8-colour version of `path`: colours 1-7 at each intensity (black does not show on black;
// bold black is gray on some terminals only), of hues near the path's, the nearest to it with
// lightness rising. A path whose top has a hue takes white only dim, because 8-colour terminals
// are often white (xterm -rv or -bg white), and there white and bold white, as the brightest
// light, would vanish: its top is instead the bright colour of that hue. (A gray has only white.)
std::vector<PaletteColour8> eight_colours_along(const std::vector<OkLab>& path) {
  const OkLab top = path.back();
  const bool hued_top = chroma_of(top) > kGrayChroma;
  std::vector<PaletteColour8> eight;
  std::vector<OkLab> shown;
  for (short colour = 1; colour < 8; ++colour) {
    for (Intensity intensity : {Intensity::Dim, Intensity::Normal, Intensity::Bold}) {
      const OkLab lab = oklab_of(eight_colour_rgb({colour, intensity}));
      const bool white = colour == kWhite && intensity != Intensity::Dim;
      if (!(white && hued_top) && hue_on_path(lab, path)) {
        eight.push_back({colour, intensity});
        shown.push_back(lab);
      }
    }
  }
  std::vector<std::size_t> taken = nearest_rising(path, shown, kEightChromaWeight);
  if (hued_top && !taken.empty()) {
    std::size_t best = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < eight.size(); ++i) {
      if (eight[i].intensity == Intensity::Bold && hue_turn(shown[i], top) < nearest) {
        best = i;
        nearest = hue_turn(shown[i], top);
      }
    }
    if (shown[best].lightness > shown[taken.back()].lightness) {
      taken.push_back(best);
    }
  }
  std::vector<PaletteColour8> colours;
  colours.reserve(taken.size());
  for (std::size_t i : taken) {
    colours.push_back(eight[i]);
  }
  return colours;
}

ColourPalette palette_of(std::string_view name, std::vector<int> anchors) {
  ColourPalette palette{name, std::move(anchors), {}, {}, {}, false};
  if (palette.anchors.size() < 2) {
    return palette;
  }
  const std::vector<OkLab> path = path_through(palette.anchors, 4096);
  for (const OkLab& colour : evenly_along(path, kDirectLevels)) {
    palette.colours24.push_back(rgb_of(colour));
  }
  // The finer depths are matched against many points of the path, so that every colour near it
  // has its chance.
  const std::vector<OkLab> fine = evenly_along(path, 512);
  std::vector<OkLab> xterm_colours;
  for (short index = 16; index < 256; ++index) {
    xterm_colours.push_back(oklab_of(xterm_rgb(index)));
  }
  for (std::size_t i : nearest_rising(fine, xterm_colours, 1.0)) {
    palette.colours256.push_back(static_cast<short>(16 + i));
  }
  palette.colours8 = eight_colours_along(fine);
  return palette;
}

// The terminal's own colours 1-15 (0 is most often its background), dimmest first by the
// lightness of xterm's defaults, which most colour schemes keep in the same order; at 8 colours
// 1-7 and, bold, their bright ones.
ColourPalette terminal_palette() {
  std::vector<PaletteColour8> order;
  for (short colour = 1; colour < 16; ++colour) {
    order.push_back(
        {static_cast<short>(colour & 7), colour < 8 ? Intensity::Normal : Intensity::Bold});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const PaletteColour8& one, const PaletteColour8& other) {
                     return oklab_of(eight_colour_rgb(one)).lightness <
                            oklab_of(eight_colour_rgb(other)).lightness;
                   });
  ColourPalette palette{"ansi", {}, {}, {}, order, true};
  for (const PaletteColour8& colour : order) {
    palette.colours24.push_back(eight_colour_rgb(colour));
    palette.colours256.push_back(
        static_cast<short>(colour.colour + (colour.intensity == Intensity::Bold ? 8 : 0)));
  }
  return palette;
}

}  // namespace

OkLab oklab_of(int rgb) {
  return oklab_of_linear({linear_of(channel(rgb, 16) / 255.0), linear_of(channel(rgb, 8) / 255.0),
                          linear_of(channel(rgb, 0) / 255.0)});
}

int rgb_of(const OkLab& colour) {
  const LinearRgb linear = linear_of_oklab(colour);
  int rgb = 0;
  for (double value : {linear.red, linear.green, linear.blue}) {
    const double encoded = encoded_of(std::clamp(value, 0.0, 1.0));
    rgb = rgb << 8 | static_cast<int>(std::lround(encoded * 255.0));
  }
  return rgb;
}

double luminance_of(int rgb) {
  return 0.2126 * linear_of(channel(rgb, 16) / 255.0) +
         0.7152 * linear_of(channel(rgb, 8) / 255.0) + 0.0722 * linear_of(channel(rgb, 0) / 255.0);
}

double oklab_distance(const OkLab& one, const OkLab& other) {
  return std::hypot(one.lightness - other.lightness, one.a - other.a, one.b - other.b);
}

double chroma_of(const OkLab& colour) {
  return std::hypot(colour.a, colour.b);
}

double hue_of(const OkLab& colour) {
  return std::atan2(colour.b, colour.a);
}

namespace {

std::vector<ColourPalette>& palette_list() {
  // The anchors, dimmest first: a start that still shows on black, the hue turning one way.
  static std::vector<ColourPalette> palettes = {
      palette_of("off", {}),
      palette_of("gray", {0x3A3A3A, 0xFFFFFF}),
      palette_of("amber", {0x4A2800, 0xA86800, 0xFFB000, 0xFFE9B8}),  // as an amber monitor
      palette_of("ice", {0x1060A0, 0x00AAFF, 0x87FFFF, 0xE0FFFF}),
      palette_of("fire", {0x800000, 0xE02000, 0xFF8C00, 0xFFE060, 0xFFFFF0}),
      palette_of("green", {0x005F00, 0x00C000, 0x80FF80, 0xE8FFE8}),  // as cmatrix's rain
      terminal_palette(),
  };
  return palettes;
}

}  // namespace

const std::vector<ColourPalette>& colour_palettes() {
  return palette_list();
}

ColourPalette custom_palette(std::string_view name, std::vector<int> anchors) {
  return palette_of(name, std::move(anchors));
}

std::size_t use_custom_palette(std::vector<int> anchors) {
  std::vector<ColourPalette>& palettes = palette_list();
  if (palettes.back().name == kCustomPalette) {
    palettes.pop_back();
  }
  palettes.push_back(palette_of(kCustomPalette, std::move(anchors)));
  return palettes.size() - 1;
}

int eight_colour_rgb(const PaletteColour8& colour) {
  static constexpr std::array<int, 8> kNormal = {0x000000, 0xCD0000, 0x00CD00, 0xCDCD00,
                                                 0x0000EE, 0xCD00CD, 0x00CDCD, 0xE5E5E5};
  static constexpr std::array<int, 8> kBright = {0x7F7F7F, 0xFF0000, 0x00FF00, 0xFFFF00,
                                                 0x5C5CFF, 0xFF00FF, 0x00FFFF, 0xFFFFFF};
  const auto index = static_cast<std::size_t>(colour.colour & 7);
  switch (colour.intensity) {
    case Intensity::Bold: return kBright[index];
    case Intensity::Dim: return kNormal[index] >> 1 & 0x7F7F7F;
    case Intensity::Normal: break;
  }
  return kNormal[index];
}

int xterm_rgb(short index) {
  if (index >= 232) {
    const int gray = 8 + 10 * (index - 232);
    return gray << 16 | gray << 8 | gray;
  }
  const int cube = std::max(0, index - 16);
  const auto level = [](int step) { return step == 0 ? 0 : 55 + 40 * step; };
  return level(cube / 36 % 6) << 16 | level(cube / 6 % 6) << 8 | level(cube % 6);
}

std::size_t find_palette(std::string_view name) {
  if (name == "grey") {
    name = "gray";
  }
  const auto& palettes = colour_palettes();
  const auto found = std::find_if(palettes.begin(), palettes.end(),
                                  [name](const ColourPalette& p) { return p.name == name; });
  return static_cast<std::size_t>(found - palettes.begin());
}

bool announces_direct_colour(const char* colorterm) {
  return colorterm != nullptr &&
         (std::strcmp(colorterm, "truecolor") == 0 || std::strcmp(colorterm, "24bit") == 0);
}

ColourDepth shown_depth(const ColourPalette& palette, ColourDepth depth) {
  return palette.terminal_colours && depth == ColourDepth::Direct ? ColourDepth::Indexed : depth;
}

std::vector<PaletteColour> palette_colours(const ColourPalette& palette, ColourDepth depth) {
  std::vector<PaletteColour> all;
  switch (depth) {
    case ColourDepth::Eight:
      for (const PaletteColour8& colour : palette.colours8) {
        all.push_back({colour.colour, colour.intensity});
      }
      break;
    case ColourDepth::Indexed:
      for (short colour : palette.colours256) {
        all.push_back({colour});
      }
      break;
    case ColourDepth::Direct:
      for (int colour : palette.colours24) {
        all.push_back({colour});
      }
      break;
  }
  return all;
}

std::vector<PaletteColour> evenly_picked(const std::vector<PaletteColour>& colours,
                                         std::size_t most) {
  if (colours.size() <= most) {
    return colours;
  }
  std::vector<PaletteColour> picked;
  for (std::size_t i = 0; i < most; ++i) {
    picked.push_back(
        colours[most == 1 ? colours.size() - 1 : i * (colours.size() - 1) / (most - 1)]);
  }
  return picked;
}

void append_sgr(const PaletteColour& colour, ColourDepth depth, bool background, std::string& out) {
  switch (depth) {
    case ColourDepth::Eight:
      out += background ? '4' : '3';
      out += static_cast<char>('0' + colour.value);
      if (!background && colour.intensity != Intensity::Normal) {
        out += colour.intensity == Intensity::Bold ? ";1" : ";2";
      }
      return;
    case ColourDepth::Indexed:
      out += background ? "48;5;" : "38;5;";
      out += std::to_string(colour.value);
      return;
    case ColourDepth::Direct:
      out += background ? "48;2;" : "38;2;";
      out += std::to_string(channel(colour.value, 16)) + ';' +
             std::to_string(channel(colour.value, 8)) + ';' +
             std::to_string(channel(colour.value, 0));
      return;
  }
}

}  // namespace donut
