#pragma once

#include <string>

#include "donut/text_frame.hpp"
#include "donut/view/terminal.hpp"

namespace donut::view {

// Below this the donut is not drawn; a short message is shown instead.
inline constexpr TerminalSize kSmallestPicture{12, 5};

// Puts one finished frame on the screen: the picture, the status line over its empty bottom
// margin, and the help box on top. One erase and one doupdate; curses sends only what changed.
void draw_frame(const TextFrame& frame, const std::string& status_line, bool help);
void draw_too_small(TerminalSize size);

}  // namespace donut::view
