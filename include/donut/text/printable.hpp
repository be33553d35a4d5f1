// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace donut {

// `text` made safe to print in a one-line message: control characters (C0, DEL, C1) and bytes
// that are not UTF-8 become \xNN, so a value echoed back can neither break the line nor send
// escape sequences to the user's terminal; characters that show nothing or reorder the line
// (zero-width spaces, bidirectional controls, a byte order mark) become \uNNNN.
std::string printable(std::string_view text);

// `text` printable and in single quotes, as messages quote a value they were given; one of more
// than 200 bytes by its start and end, with its length: 'abc...xyz' (60000 bytes).
std::string in_quotes(std::string_view text);

}  // namespace donut
