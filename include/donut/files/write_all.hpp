// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace donut {

// All of `bytes` to `fd`, however many writes that takes: short writes go on where they
// stopped, EINTR is tried again, and a descriptor in non-blocking mode (EAGAIN, as a terminal
// that another program left O_NONBLOCK) is waited for in poll() until it takes more, sleeping,
// never spinning. Returns 0, or the errno that stopped it (EIO for a descriptor that takes
// nothing and reports an error or a hang-up). errno itself is left as it was.
// Async-signal-safe (write and poll only, nothing allocated): the crash handler uses it too.
int write_all(int fd, std::string_view bytes) noexcept;

// `fd`'s flags as they were, O_NONBLOCK now cleared from them on its open file (shared with every
// process that has it); -1 when they cannot be read. For a descriptor that stdio or curses writes
// to, which give up on EAGAIN.
int clear_nonblocking(int fd) noexcept;

}  // namespace donut
