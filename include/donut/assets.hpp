#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace donut {

// Where the ramps may be, in order: next to the executable (the build tree), the share directory
// beside its bin directory (an installed copy, wherever the prefix), the configured install path.
std::vector<std::filesystem::path> ramp_search_path(const std::filesystem::path& executable);

// The first of those that exists, if any.
std::optional<std::filesystem::path> find_ramp_directory(const std::filesystem::path& executable);

// This process's executable, from /proc/self/exe, or `fallback` when that cannot be read.
std::filesystem::path current_executable(const std::filesystem::path& fallback);

}  // namespace donut
