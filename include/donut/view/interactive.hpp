// SPDX-License-Identifier: MIT
#pragma once

#include "donut/options/options.hpp"
#include "donut/ramps/ramp.hpp"

namespace donut::view {

// Runs the full-screen donut until the user quits; returns the exit status. When a termination
// signal ends it, restores the terminal and dies of that signal instead of returning.
int run_interactive(const Options& options, const RampLibrary& ramps);

}  // namespace donut::view
