#pragma once

#include <string>

#include "donut/model.hpp"

namespace donut {

// The status line: pause state, rates, R, samples, projection, ramp, fps and the help hint.
// Fields that do not fit in `width` columns are dropped, least useful first.
std::string status_line(const Model& model, const std::string& ramp_name, int width);

}  // namespace donut
