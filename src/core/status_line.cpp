#include "donut/status_line.hpp"

#include "donut/lighting.hpp"
#include "donut/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace donut {
namespace {

struct Field {
  int priority = 0;  // lower is kept longer
  std::array<char, 96> text{};
  int length = 0;
};

__attribute__((format(printf, 3, 4))) void format(Field& field, int priority, const char* pattern,
                                                  ...) {
  field.priority = priority;
  std::va_list values;
  va_start(values, pattern);
  const int written = std::vsnprintf(field.text.data(), field.text.size(), pattern, values);
  va_end(values);
  field.length = std::clamp(written, 0, static_cast<int>(field.text.size()) - 1);
}

// Rounded as printed, without a minus sign on zero (0.6 - 3 * 0.2 is -1e-16).
double shown(double value) {
  return std::round(value * 100.0) / 100.0 + 0.0;
}

}  // namespace

void compose_status_line(const Model& model, std::string_view ramp_name, int width,
                         double measured_fps, std::string& line) {
  const DonutState& state = model.state();
  const SampleCounts counts = model.cloud().counts();
  const bool lagging = measured_fps > 0.0 && measured_fps < 0.9 * model.fps();
  const std::string_view light = state.light < 0
                                     ? std::string_view("custom")
                                     : light_presets()[static_cast<std::size_t>(state.light)].name;
  const std::string_view colour = colour_palettes()[state.palette].name;
  // In the order shown; the priority says what stays when the line is short (lower stays).
  std::array<Field, 11> fields;
  format(fields[0], 0, "%s", state.paused ? "PAUSED" : "");
  format(fields[1], 1, "x %.2f y %.2f z %.2f", shown(state.rates.alpha), shown(state.rates.beta),
         shown(state.rates.gamma));
  format(fields[2], 2, "R %.2f", state.major_radius);
  format(fields[3], 7, "samples %dx%d", counts.theta, counts.phi);
  if (model.density() == 1.0) {
    format(fields[4], 4, "%s", "");
  } else {
    format(fields[4], 4, "density %.2f", model.density());
  }
  format(fields[5], 5, "%s", state.projection == Projection::Perspective ? "persp" : "ortho");
  format(fields[6], 6, "light %.*s", static_cast<int>(light.size()), light.data());
  format(fields[7], 4, "ramp %.*s", static_cast<int>(ramp_name.size()), ramp_name.data());
  if (state.palette == kPaletteOff) {
    format(fields[8], 5, "%s", "");
  } else {
    format(fields[8], 5, "colour %.*s", static_cast<int>(colour.size()), colour.data());
  }
  if (state.paused) {
    format(fields[9], 8, "%s", "");
  } else if (lagging) {
    format(fields[9], 3, "%.0f/%d fps", measured_fps, model.fps());
  } else {
    format(fields[9], 8, "%d fps", model.fps());
  }
  format(fields[10], 3, "%s", "? help");

  // Take fields by priority until one does not fit (two columns between fields), so that a
  // field never shows while a more useful one is left out; show them in order.
  std::array<bool, fields.size()> shown{};
  int used = -2;
  bool full = false;
  for (int priority = 0; priority <= 8 && !full; ++priority) {
    for (std::size_t i = 0; i < fields.size() && !full; ++i) {
      const int cost = fields[i].length + 2;
      if (fields[i].priority != priority || fields[i].length == 0) {
        continue;
      }
      full = used + cost > width;
      shown[i] = !full;
      used += full ? 0 : cost;
    }
  }
  line.clear();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (shown[i]) {
      if (!line.empty()) {
        line += "  ";
      }
      line.append(fields[i].text.data(), static_cast<std::size_t>(fields[i].length));
    }
  }
}

std::string status_line(const Model& model, std::string_view ramp_name, int width,
                        double measured_fps) {
  std::string line;
  compose_status_line(model, ramp_name, width, measured_fps, line);
  return line;
}

}  // namespace donut
