#pragma once

#include <string>
#include <string_view>

#include "donut/keys.hpp"
#include "donut/model.hpp"

namespace donut {

// A setting the user has just changed: the status line keeps it first for a while, so that
// the key gets a visible answer even when the line is short.
enum class StatusField { None, Radius, Density, Projection, Light, Ramp, Colour };
StatusField field_changed_by(Action action);

struct StatusExtras {
  double measured_fps = 0.0;  // 0 when unknown
  StatusField featured = StatusField::None;
  bool colour_unavailable = false;  // the terminal cannot show the palette
};

// The status line: PAUSED (or the frame rate), the rates in rad/s (labelled by their keys x, y,
// z), R, the sample counts, the density (when not 1), projection, light, ramp, colour (when on)
// and the help hint. When `width` columns are too few, fields give way in a fixed order (see
// Keep in status_line.cpp): frame rate, samples, light, colour, projection, ramp, density, help,
// R, rates; a measured rate below the target stays until R goes, a palette the terminal cannot
// show until the help goes, and the featured field is kept first. Writes into `line`, reusing its
// storage, so that drawing a frame does not allocate.
void compose_status_line(const Model& model, std::string_view ramp_name, int width,
                         const StatusExtras& extras, std::string& line);

std::string status_line(const Model& model, std::string_view ramp_name, int width,
                        const StatusExtras& extras = {});

}  // namespace donut
