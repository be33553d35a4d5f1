// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace donut {

// Whether the locale's character set (LC_CTYPE, as setlocale set it) is UTF-8: only then can a
// terminal be sent glyphs outside ASCII.
bool unicode_locale();

// The locale's character set, as nl_langinfo names it ("UTF-8", "ANSI_X3.4-1968"), and the
// LC_CTYPE locale itself ("C", "en_US.UTF-8"), for messages.
std::string character_set();
std::string ctype_locale();

// "LANG='en_US.UTF-8' is not installed here" when the variable that decides LC_CTYPE names a
// locale that glibc cannot make, else "": why the UTF-8 locale asked for is not in force, said
// in these words by the messages and the status line alike.
std::string missing_locale_note();

// What to say when a ramp's glyphs (`what` is "ramp 'NAME' has non-ASCII glyphs") or a mode's
// ("--mode braille draws Unicode glyphs") cannot be shown in this locale: the InputError message,
// naming the locale and how to fix it.
std::string needs_unicode_message(const std::string& what, const std::string& otherwise);

// The `what` for a ramp or a mode asked for where `origin` says (its option, or a config file's
// line): "ramp 'dots' has non-ASCII glyphs", "config file 'F', line 2: mode braille draws
// Unicode glyphs".
std::string unshowable_ramp(const std::string& origin, const std::string& name);
std::string unshowable_mode(const std::string& origin, std::string_view name);

}  // namespace donut
