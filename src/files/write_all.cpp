// SPDX-License-Identifier: MIT
#include "donut/files/write_all.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace donut {
namespace {

// Sleeps until `fd` takes more bytes. Returns 0, or the errno to give up with: a descriptor
// that reports only an error or a hang-up would stay "ready" and never take anything.
int wait_writable(int fd) noexcept {
  for (;;) {
    pollfd writable{fd, POLLOUT, 0};
    const int ready = ::poll(&writable, 1, -1);
    if (ready < 0) {
      if (errno == EINTR) {
        continue;
      }
      return errno;
    }
    if ((writable.revents & POLLOUT) != 0) {
      return 0;
    }
    if ((writable.revents & POLLNVAL) != 0) {
      return EBADF;
    }
    if ((writable.revents & (POLLERR | POLLHUP)) != 0) {
      return EIO;
    }
  }
}

}  // namespace

int write_all(int fd, std::string_view bytes) noexcept {
  const int saved_errno = errno;
  int error = 0;
  while (error == 0 && !bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(written));
    } else if (written == 0) {
      error = EIO;
    } else if (errno == EAGAIN) {  // EWOULDBLOCK on Linux
      error = wait_writable(fd);
    } else if (errno != EINTR) {
      error = errno;
    }
  }
  errno = saved_errno;
  return error;
}

int clear_nonblocking(int fd) noexcept {
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0 && (flags & O_NONBLOCK) != 0) {
    ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  }
  return flags;
}

}  // namespace donut
