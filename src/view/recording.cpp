// SPDX-License-Identifier: MIT
#include "donut/view/recording.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>

#include "donut/input_error.hpp"

namespace donut::view {
namespace {

SystemError system_error(const std::string& what) {
  return SystemError("--record: " + what + ": " + std::strerror(errno));
}

void close_if_open(int& fd) {
  if (fd >= 0) {
    ::close(fd);
    fd = -1;
  }
}

// All of `bytes` to `fd`, however many writes that takes; gives up on an error (a terminal
// that went away), as curses does.
void write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(written));
    } else if (written == 0 || errno != EINTR) {
      return;
    }
  }
}

// Room for a frame on its way: a full repaint of 200x60 cells in colour is about this much.
constexpr rlim_t kRoomForFrames = rlim_t{64} << 10;

}  // namespace

void check_room_for_recording() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      limit.rlim_cur < kRoomForFrames) {
    throw InputError(
        "--record needs a file size limit of at least 64 KiB (each frame passes "
        "through a memory file), but ulimit -f allows " +
        std::to_string(limit.rlim_cur) +
        " bytes; raise it (ulimit -f unlimited) or leave out --record");
  }
}

RecordingTee::RecordingTee(OutputFile& recording) : recording_(recording) {
  terminal_ = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  error_output_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  sink_ = ::memfd_create("donut-tui-output", MFD_CLOEXEC);
  if (terminal_ < 0 || error_output_ < 0 || sink_ < 0) {
    const SystemError error = system_error("cannot set up the recording");
    close_if_open(terminal_);
    close_if_open(error_output_);
    close_if_open(sink_);
    throw error;
  }
  if (::dup2(sink_, STDOUT_FILENO) < 0 || ::dup2(terminal_, STDERR_FILENO) < 0) {
    const SystemError error = system_error("cannot set up the recording");
    put_back();
    throw error;
  }
}

RecordingTee::~RecordingTee() {
  send();
  put_back();
}

void RecordingTee::put_back() {
  if (terminal_ >= 0) {
    ::dup2(terminal_, STDOUT_FILENO);
  }
  if (error_output_ >= 0) {
    ::dup2(error_output_, STDERR_FILENO);
  }
  close_if_open(terminal_);
  close_if_open(error_output_);
  close_if_open(sink_);
}

void RecordingTee::start(TerminalSize size) {
  const char* term = std::getenv("TERM");
  writer_.emplace(
      recording_,
      AsciicastHeader{size.columns, size.rows, std::time(nullptr), term != nullptr ? term : ""},
      Clock::now());
}

void RecordingTee::send() {
  struct stat status {};
  if (sink_ < 0 || ::fstat(sink_, &status) != 0 || status.st_size <= 0) {
    return;
  }
  bytes_.resize(static_cast<std::size_t>(status.st_size));
  std::size_t got = 0;
  while (got < bytes_.size()) {
    const ssize_t read =
        ::pread(sink_, bytes_.data() + got, bytes_.size() - got, static_cast<off_t>(got));
    if (read <= 0 && !(read < 0 && errno == EINTR)) {
      break;
    }
    got += read > 0 ? static_cast<std::size_t>(read) : 0;
  }
  bytes_.resize(got);
  // Empty again, and curses' next write at its start (the offset is shared with stdout).
  // (A memfd always shrinks; were it not to, the next frame would carry this one again.)
  const int emptied = ::ftruncate(sink_, 0);
  static_cast<void>(emptied);
  ::lseek(sink_, 0, SEEK_SET);
  write_all(terminal_, bytes_);
  if (writer_) {
    writer_->output(Clock::now(), bytes_);
  }
}

void RecordingTee::resized(TerminalSize size) {
  send();
  if (writer_) {
    writer_->resize(Clock::now(), size.columns, size.rows);
  }
}

}  // namespace donut::view
