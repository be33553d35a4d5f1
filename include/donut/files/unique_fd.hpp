// SPDX-License-Identifier: MIT
#pragma once

#include <unistd.h>

namespace donut {

// One open file descriptor, closed when its owner goes: moved, never copied. -1 holds none.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) noexcept : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    reset(other.release());
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() { reset(); }

  int get() const noexcept { return fd_; }
  bool valid() const noexcept { return fd_ >= 0; }
  // Gives the descriptor up, unclosed.
  int release() noexcept {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  // Closes the one held (if any) and holds `fd`. Returns close()'s result: 0, or -1 with errno.
  int reset(int fd = -1) noexcept {
    const int old = fd_;
    fd_ = fd;
    return old >= 0 && old != fd ? ::close(old) : 0;
  }

 private:
  int fd_ = -1;
};

}  // namespace donut
