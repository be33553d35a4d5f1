#include "donut/status_line.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace donut {
namespace {

struct Field {
  int priority;  // lower is kept longer
  std::string text;
};

std::string fixed2(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

}  // namespace

std::string status_line(const Model& model, const std::string& ramp_name, int width) {
  const DonutState& state = model.state();
  const SampleCounts counts = model.cloud().counts();
  std::string samples = std::to_string(counts.theta) + "x" + std::to_string(counts.phi) +
                        (state.samples ? " samples" : " auto");
  if (state.density != 1.0) {
    samples += " x" + fixed2(state.density);
  }
  const std::vector<Field> fields = {
      {0, state.paused ? "PAUSED" : ""},
      {1, "alpha " + fixed2(state.rates.alpha) + " beta " + fixed2(state.rates.beta) + " gamma " +
              fixed2(state.rates.gamma) + " rad/s"},
      {2, "R " + fixed2(state.major_radius)},
      {5, samples},
      {6, state.projection == Projection::Perspective ? "perspective" : "orthographic"},
      {3, "ramp " + ramp_name},
      {7, std::to_string(model.fps()) + " fps"},
      {4, "? help"},
  };
  // Drop the least useful fields until the rest fit.
  for (int keep = 7; keep >= 0; --keep) {
    std::string line;
    for (const Field& field : fields) {
      if (field.priority <= keep && !field.text.empty()) {
        line += (line.empty() ? "" : "  ") + field.text;
      }
    }
    if (static_cast<int>(line.size()) <= width || keep == 0) {
      return line.substr(0, static_cast<std::size_t>(std::max(0, width)));
    }
  }
  return {};
}

}  // namespace donut
