// SPDX-License-Identifier: MIT
#include "donut/options/option_readers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "donut/colour/palette.hpp"
#include "donut/options/option_factories.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/sampling.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/ui/looks.hpp"

namespace donut::option_rows {
namespace {

// The most anchors a palette of one's own takes.
constexpr std::size_t kMostAnchors = 16;

// "#RRGGBB" as 0xRRGGBB, or -1.
int colour_of(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') {
    return -1;
  }
  int rgb = 0;
  for (const char digit : text.substr(1)) {
    const auto lower = static_cast<char>(digit | 0x20);
    const int value = digit >= '0' && digit <= '9'   ? digit - '0'
                      : lower >= 'a' && lower <= 'f' ? lower - 'a' + 10
                                                     : -1;
    if (value < 0) {
      return -1;
    }
    rgb = rgb << 4 | value;
  }
  return rgb;
}

}  // namespace

void read_light(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options) {
  DonutState& start = options.start;
  if (text.find(',') == std::string::npos) {
    const std::size_t preset = index_of(row.choices, text);
    if (preset >= row.choices.size()) {
      throw InputError(label + " " + in_quotes(text) + " is unknown; use X,Y,Z or one of " +
                       comma_list(row.choices));
    }
    start.toward_light = light_presets().at(preset).toward;
    start.light = static_cast<int>(preset);
    return;
  }
  const auto light = row.numbers(text, 3, label);
  // Scaled by the largest component first, so that neither 1e300 nor 1e-300 overflows.
  const double largest = std::max({std::abs(light[0]), std::abs(light[1]), std::abs(light[2])});
  if (largest == 0.0) {
    throw InputError(label + " " + text + " has no direction; give a non-zero X,Y,Z");
  }
  const Vec3d direction{light[0] / largest, light[1] / largest, light[2] / largest};
  start.toward_light = (1.0 / length(direction)) * direction;
  // A preset's direction is that preset, so that `l` goes on from it.
  start.light = find_light_preset(start.toward_light);
}

// A look's fields, read before the options that set them one by one (which follow it in the
// table), so that those override it; its ramp by name, found with the others later.
void read_look(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options) {
  const std::size_t index = read_choice(row, text, label, index_of(row.choices, text));
  const Look& look = looks()[index];
  wear_look(look, RampLibrary{}, options.start);
  options.ramp = std::string(look.ramp);
  options.ramp_origin = label + " " + text;
  options.look = index;
}

void read_samples(const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options) {
  const auto [theta, phi] = parse_dimensions(text, label, "400x136");
  require_range(theta, *row.bounds, label, text);
  require_range(phi, *row.bounds, label, text);
  const SampleCounts counts{theta, phi};
  if (counts.total() > kMaxSamples) {
    throw InputError(label + " " + text + " is " + std::to_string(counts.total()) +
                     " samples; use at most " + std::to_string(kMaxSamples));
  }
  options.start.samples = counts;
}

void read_size(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options) {
  const auto [width, height] = parse_dimensions(text, label, "80x24");
  const auto outside = [](int value, const Bounds& bounds) {
    return value < bounds.low || value > bounds.high;
  };
  if (outside(width, *row.bounds) || outside(height, *row.second_bounds)) {
    throw InputError(label + " " + text + " is out of range; use " + row.range());
  }
  options.width = width;
  options.height = height;
}

void read_ramp(const OptionRow&, const std::string& text, const std::string& label,
               Options& options) {
  options.ramp = text;
  options.ramp_origin = label;
}

// --palette: #RRGGBB anchors, dimmest first, made into the palette "mine" and put in use.
void read_palette(const OptionRow&, const std::string& text, const std::string& label,
                  Options& options) {
  std::vector<int> anchors;
  std::string_view rest = text;
  std::string_view previous;
  while (!text.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const int rgb = colour_of(item);
    if (rgb < 0) {
      throw InputError(label + " " + in_quotes(std::string(item)) +
                       " is not a colour; write each as #RRGGBB, like \"#ff8000\"");
    }
    if (!anchors.empty() && oklab_of(rgb).lightness <= oklab_of(anchors.back()).lightness) {
      throw InputError(label + " " + in_quotes(std::string(item)) + " is not lighter than " +
                       in_quotes(std::string(previous)) + "; give the colours dimmest first");
    }
    anchors.push_back(rgb);
    previous = item;
    if (comma == std::string_view::npos) {
      break;
    }
    rest.remove_prefix(comma + 1);
  }
  if (anchors.size() < 2 || anchors.size() > kMostAnchors) {
    throw InputError(label + " takes 2 to " + std::to_string(kMostAnchors) +
                     " colours, dimmest first, like [\"#201000\", \"#ff8000\", \"#ffffe0\"]; got " +
                     std::to_string(anchors.size()));
  }
  options.start.palette = use_custom_palette(std::move(anchors));
}

// --shape NAME[:KEY=VALUE,...]: a row of the surface table and any of its parameters.
void read_shape(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options) {
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const auto shape = find_surface(name);
  if (!shape) {
    throw InputError(label + " " + in_quotes(name) + " is unknown; use one of " + surface_names());
  }
  const SurfaceSpec& spec = surface_table()[*shape];
  DonutState& start = options.start;
  start.shape = *shape;
  std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string pair = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const std::size_t equals = pair.find('=');
    const std::string key = pair.substr(0, equals);
    std::size_t k = 0;
    while (k < spec.parameter_count && spec.parameters[k].key != key) {
      ++k;
    }
    if (equals == std::string::npos || k == spec.parameter_count) {
      std::string keys;
      for (std::size_t i = 0; i < spec.parameter_count; ++i) {
        keys += (keys.empty() ? "" : ", ") + std::string(spec.parameters[i].key);
      }
      std::string message = label + " " + in_quotes(pair) + ": " + std::string(spec.name);
      if (keys.empty()) {
        message += " takes no parameters";
      } else {
        message += " takes KEY=VALUE with KEY one of ";
        message += keys;
      }
      throw InputError(message);
    }
    const SurfaceParameter& parameter = spec.parameters[k];
    const OptionRow bounded{.bounds = Bounds{parameter.low, parameter.high}};
    std::string what = label;
    what += ' ';
    what += key;
    const std::string number = pair.substr(equals + 1);
    const double value =
        parameter.whole ? bounded.integer(number, what) : bounded.number(number, what);
    if (spec.kind == SurfaceKind::Torus && k == 0) {
      start.major_radius = value;  // the torus's R is --radius's
    } else {
      start.shape_values[*shape][k] = value;
    }
  }
  (void)row;
}

// The man page's sentence for --shape: every surface and its parameters, from the table.
std::string shape_details() {
  std::string text = "the surface drawn, and any of its parameters: ";
  for (const SurfaceSpec& spec : surface_table()) {
    text += std::string(spec.name) + " (" + std::string(spec.description);
    for (std::size_t k = 0; k < spec.parameter_count; ++k) {
      const SurfaceParameter& p = spec.parameters[k];
      text += "; " + std::string(p.key) + ", " + std::string(p.description) + ", " +
              (p.whole ? "a whole number " : "") + number_text(p.low) + " to " +
              number_text(p.high) + ", default " + number_text(p.default_value);
    }
    text += "), ";
  }
  text.resize(text.size() - 2);
  return text + "; n and N step through them, - and + change the first parameter";
}

}  // namespace donut::option_rows
