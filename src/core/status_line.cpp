#include "donut/status_line.hpp"

#include <cstdio>
#include <vector>

namespace donut {
namespace {

struct Field {
  int priority;  // lower is kept longer
  std::string text;
};

std::string fixed(double value, int decimals = 2) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

std::string status_line(const Model& model, const std::string& ramp_name, int width,
                        double measured_fps) {
  const DonutState& state = model.state();
  const SampleCounts counts = model.cloud().counts();
  std::string samples = std::to_string(counts.theta) + "x" + std::to_string(counts.phi);
  if (state.density != 1.0) {
    samples += " x" + fixed(state.density);
  }
  const bool lagging = measured_fps > 0.0 && measured_fps < 0.9 * model.fps();
  const std::string fps =
      (lagging ? fixed(measured_fps, 0) + "/" : "") + std::to_string(model.fps()) + " fps";
  const std::vector<Field> fields = {
      {0, state.paused ? "PAUSED" : ""},
      {1, "x " + fixed(state.rates.alpha) + " y " + fixed(state.rates.beta) + " z " +
              fixed(state.rates.gamma) + " rad/s"},
      {2, "R " + fixed(state.major_radius)},
      {5, samples},
      {6, state.projection == Projection::Perspective ? "persp" : "ortho"},
      {4, "ramp " + ramp_name},
      {lagging ? 3 : 7, fps},
      {3, "? help"},
  };
  // Take fields by priority while they fit (two columns between fields), show them in order.
  std::vector<bool> shown(fields.size(), false);
  int used = -2;
  for (int priority = 0; priority <= 7; ++priority) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const int cost = static_cast<int>(fields[i].text.size()) + 2;
      if (fields[i].priority == priority && !fields[i].text.empty() && used + cost <= width) {
        shown[i] = true;
        used += cost;
      }
    }
  }
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (shown[i]) {
      line += (line.empty() ? "" : "  ") + fields[i].text;
    }
  }
  return line;
}

}  // namespace donut
