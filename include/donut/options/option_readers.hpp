// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "donut/options/option_table.hpp"
#include "donut/options/options.hpp"

// The readers of the option rows whose values no factory makes (option_factories.hpp makes the
// rest), each the `read` of one row of option_table.cpp; InputError names the option as `label`.
namespace donut::option_rows {

// --light X,Y,Z or a preset's name.
void read_light(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options);
// --look NAME.
void read_look(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options);
// --samples TxP.
void read_samples(const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options);
// --size WxH.
void read_size(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options);
// --ramp NAME|PATH, looked up later with the other ramps.
void read_ramp(const OptionRow& row, const std::string& text, const std::string& label,
               Options& options);
// --palette #RRGGBB,...
void read_palette(const OptionRow& row, const std::string& text, const std::string& label,
                  Options& options);
// --shape NAME[:KEY=VALUE,...].
void read_shape(const OptionRow& row, const std::string& text, const std::string& label,
                Options& options);

// The man page's sentence for --shape: every surface and its parameters, from the surface table.
std::string shape_details();

}  // namespace donut::option_rows
