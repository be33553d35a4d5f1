// SPDX-License-Identifier: MIT
#include "donut/text/unicode_locale.hpp"

#include <langinfo.h>
#include <locale.h>

#include <clocale>
#include <cstdlib>
#include <cstring>

#include "donut/text/printable.hpp"

namespace donut {

bool unicode_locale() {
  return std::strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
}

std::string character_set() {
  return nl_langinfo(CODESET);
}

std::string ctype_locale() {
  const char* name = std::setlocale(LC_CTYPE, nullptr);
  return name == nullptr ? "?" : name;
}

std::string missing_locale_note() {
  for (const char* variable : {"LC_ALL", "LC_CTYPE", "LANG"}) {
    const char* value = std::getenv(variable);
    if (value != nullptr && *value != '\0') {
      if (const locale_t probe = ::newlocale(LC_CTYPE_MASK, value, locale_t{});
          probe != locale_t{}) {
        ::freelocale(probe);
        return "";
      }
      return std::string(variable) + "=" + in_quotes(value) + " is not installed here";
    }
  }
  return "";
}

std::string needs_unicode_message(const std::string& what, const std::string& otherwise) {
  const std::string missing = missing_locale_note();
  return what + ", which need a UTF-8 locale (" + ctype_locale() + " uses " + character_set() +
         (missing.empty() ? "" : "; " + missing + ", see locale -a") +
         "; for example LC_ALL=C.UTF-8), or " + otherwise;
}

// A config file's label ("config file 'F', line 2: ramp") says where; the option's adds nothing.
std::string unshowable_ramp(const std::string& origin, const std::string& name) {
  return (origin == "--ramp" ? std::string("ramp") : origin) + " " + in_quotes(name) +
         " has non-ASCII glyphs";
}

std::string unshowable_mode(const std::string& origin, std::string_view name) {
  return origin + " " + std::string(name) + " draws Unicode glyphs";
}

}  // namespace donut
