#pragma once

#include <filesystem>
#include <string>

#include "donut/options.hpp"
#include "donut/ramp.hpp"

namespace donut {

// The installed ramps, with --ramp resolved: a library name, or else a file, which joins the
// library. Sets options.start.ramp to its index. Throws InputError when it cannot.
RampLibrary load_ramps(Options& options, const std::filesystem::path& executable);

// --list-ramps: one line per ramp, name then glyphs then where it came from.
std::string ramp_listing(const RampLibrary& ramps);

}  // namespace donut
