#include "donut/view/terminfo.hpp"

#include <curses.h>
#include <term.h>
#include <unistd.h>

namespace donut::view {

TerminfoProbe probe_terminfo(const char* term) {
  int status = 0;
  if (setupterm(term, STDOUT_FILENO, &status) != OK) {
    return status == -1 ? TerminfoProbe::NoDatabase : TerminfoProbe::UnknownType;
  }
  const bool can_move = !terminfo_string("cup").empty();
  del_curterm(cur_term);
  return can_move ? TerminfoProbe::Usable : TerminfoProbe::CannotMoveCursor;
}

std::string terminfo_string(const char* name) {
  const char* value = tigetstr(name);
  // tigetstr answers (char*)-1 for a name that is not a string capability.
  if (value == nullptr || value == reinterpret_cast<const char*>(-1)) {
    return {};
  }
  return value;
}

int terminfo_number(const char* name) {
  const int value = tigetnum(name);
  return value < 0 ? -1 : value;  // -2: not a number capability
}

}  // namespace donut::view
