#pragma once

#include <string>
#include <string_view>

#include "donut/model.hpp"

namespace donut {

// The status line: pause state (or the frame rate), rates in rad/s (labelled by their keys x, y,
// z), R, sample counts and density, projection, light, ramp, colour (when on) and the help hint.
// Fields that do not fit in `width` columns are dropped, least useful first: frame rate, samples,
// light and colour, projection. `measured_fps` (0 when unknown) is shown next to the target when
// the program cannot keep up. Writes into `line`, reusing its storage, so that drawing a frame
// does not allocate.
void compose_status_line(const Model& model, std::string_view ramp_name, int width,
                         double measured_fps, std::string& line);

std::string status_line(const Model& model, std::string_view ramp_name, int width,
                        double measured_fps = 0.0);

}  // namespace donut
