#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace donut {

// Reads a regular file of at most `max_bytes`. Throws InputError naming `what` and the path when it
// is missing, not a regular file, unreadable or too large.
std::string read_small_file(const std::filesystem::path& path, std::size_t max_bytes,
                            const std::string& what);

}  // namespace donut
