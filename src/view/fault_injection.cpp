// SPDX-License-Identifier: MIT
#include "donut/view/fault_injection.hpp"

#ifdef DONUT_FAULT_INJECTION
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>
#endif

namespace donut::view {

#ifdef DONUT_FAULT_INJECTION

void inject_fault_if_asked() {
  const char* fault = std::getenv("DONUT_TUI_FAULT");
  if (fault == nullptr) {
    return;
  }
  const std::string kind = fault;
  if (kind == "exception") {
    throw std::runtime_error("fault injected by DONUT_TUI_FAULT");
  }
  const int signal = kind == "segv"    ? SIGSEGV
                     : kind == "abort" ? SIGABRT
                     : kind == "fpe"   ? SIGFPE
                     : kind == "bus"   ? SIGBUS
                                       : 0;
  if (signal != 0) {
    std::raise(signal);
  }
}

void inject_start_fault_if_asked() {
  const char* fault = std::getenv("DONUT_TUI_FAULT");
  if (fault != nullptr && std::string(fault) == "segv-before-frame") {
    std::raise(SIGSEGV);
  }
}

#else

void inject_fault_if_asked() {}
void inject_start_fault_if_asked() {}

#endif

}  // namespace donut::view
