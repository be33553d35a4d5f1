// SPDX-License-Identifier: MIT
#pragma once

namespace donut::view {

// Called once, after the first frame. In donut-tui-faults, the build the exit-path tests use,
// DONUT_TUI_FAULT=exception|segv|abort|fpe|bus makes it fail that way; in donut-tui it does
// nothing, so an installed binary has no such hook.
void inject_fault_if_asked();
// Called once, with the curses session started but before the first frame:
// DONUT_TUI_FAULT=segv-before-frame raises SIGSEGV there (donut-tui-faults only).
void inject_start_fault_if_asked();

}  // namespace donut::view
