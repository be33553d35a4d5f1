// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace donut {

// Reads a regular file of at most `max_bytes`. Throws InputError naming `what` and the path when it
// is missing, not a regular file, unreadable or too large.
std::string read_small_file(const std::filesystem::path& path, std::size_t max_bytes,
                            const std::string& what);

// The lines of a text file's contents, as config and ramp files are read: a UTF-8 byte order mark
// left out, split at '\n', each without a trailing '\r'. Views into `text`.
std::vector<std::string_view> text_lines(std::string_view text);

// `text` without the spaces and tabs at either end.
std::string_view trimmed(std::string_view text);

}  // namespace donut
