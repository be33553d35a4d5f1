// SPDX-License-Identifier: MIT
#include "donut/view/recording.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <new>
#include <string>
#include <system_error>
#include <utility>

#include "donut/files/write_all.hpp"
#include "donut/text/input_error.hpp"
#include "donut/view/signals.hpp"

namespace donut::view {
namespace {

SystemError system_error(const std::string& what, int error) {
  return SystemError("--record: " + what + ": " + std::strerror(error));
}

// The smallest file size limit a recording starts under: its header and first frames.
constexpr rlim_t kRoomForFrames = rlim_t{64} << 10;
// What the recording keeps of the file size limit for its last event, the terminal's restore
// (a few hundred bytes), or the crash handler's.
constexpr off_t kRoomForRestore = 4096;
// What the pipe is asked to hold (the system may give less), so that a frame's bytes are
// mostly taken in one read.
constexpr int kPipeSize = 1 << 20;
constexpr std::size_t kReadChunk = std::size_t{64} << 10;

}  // namespace

void check_room_for_recording() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      limit.rlim_cur < kRoomForFrames) {
    throw InputError(
        "--record needs a file size limit of at least 64 KiB (a recording's first frames "
        "take that much), but ulimit -f allows " +
        std::to_string(limit.rlim_cur) +
        " bytes; raise it (ulimit -f unlimited) or leave out --record");
  }
}

RecordingTee::RecordingTee(OutputFile& recording) : recording_(recording) {
  terminal_.reset(::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3));
  error_output_.reset(::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3));
  int ends[2] = {-1, -1};
  const bool piped = ::pipe2(ends, O_CLOEXEC) == 0;
  const int error = errno;
  // Owned at once: closed whatever fails below.
  UniqueFd pipe_output(piped ? ends[0] : -1);
  const UniqueFd pipe_input(piped ? ends[1] : -1);  // standard output's copy is the only one kept
  if (!terminal_.valid() || !error_output_.valid() || !piped) {
    throw system_error("cannot set up the recording", error);
  }
  pipe_ = std::move(pipe_output);
  ::fcntl(pipe_.get(), F_SETFL, O_NONBLOCK);
  ::fcntl(pipe_.get(), F_SETPIPE_SZ, kPipeSize);  // best effort: the drain keeps up anyway
  chunk_.resize(kReadChunk);
  if (::dup2(pipe_input.get(), STDOUT_FILENO) < 0 || ::dup2(terminal_.get(), STDERR_FILENO) < 0) {
    const SystemError failed = system_error("cannot set up the recording", errno);
    put_back();
    throw failed;
  }
  // The drain takes no signals: they stay the main thread's, as if it were alone. All but the
  // crash signals, which go to the thread that faults: blocked, one would kill the process
  // without the terminal's restore.
  sigset_t all;
  sigset_t before;
  sigfillset(&all);
  for (const int signal : kCrashSignals) {
    sigdelset(&all, signal);
  }
  ::pthread_sigmask(SIG_BLOCK, &all, &before);
  try {
    drain_ = std::thread([this] { drain(); });
  } catch (const std::system_error& failed) {
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    put_back();
    throw system_error("cannot set up the recording", failed.code().value());
  } catch (...) {
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    put_back();
    throw;
  }
  ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

RecordingTee::~RecordingTee() {
  put_back();
  send();
}

void RecordingTee::put_back() {
  // Standard output back to the terminal closes the pipe's input: the drain sees its end.
  if (terminal_.valid()) {
    ::dup2(terminal_.get(), STDOUT_FILENO);
  }
  if (drain_.joinable()) {
    drain_.join();
  }
  if (error_output_.valid()) {
    ::dup2(error_output_.get(), STDERR_FILENO);
  }
  error_output_.reset();
}

void RecordingTee::drain() {
  for (;;) {
    pollfd readable{pipe_.get(), POLLIN, 0};
    if (::poll(&readable, 1, -1) < 0 && errno != EINTR) {
      return;
    }
    const std::lock_guard lock(mutex_);
    if (!take_available()) {
      return;
    }
  }
}

bool RecordingTee::take_available() {
  for (;;) {
    const ssize_t got = ::read(pipe_.get(), chunk_.data(), chunk_.size());
    if (got > 0) {
      drained_.append(chunk_.data(), static_cast<std::size_t>(got));
    } else if (got == 0) {
      return false;  // standard output is the terminal again
    } else if (errno != EINTR) {
      return errno == EAGAIN;  // all read, for now
    }
  }
}

void RecordingTee::start(TerminalSize size) {
  recording_.keep_room(kRoomForRestore);
  const char* term = std::getenv("TERM");
  writer_.emplace(
      recording_,
      AsciicastHeader{size.columns, size.rows, std::time(nullptr), term != nullptr ? term : ""},
      Clock::now());
}

void RecordingTee::send() {
  {
    // All that curses' writes, which have returned, put in the pipe: what the drain took, and
    // what it has not read yet.
    const std::lock_guard lock(mutex_);
    if (pipe_.valid()) {
      take_available();
    }
    bytes_.swap(drained_);
    drained_.clear();
  }
  if (bytes_.empty()) {
    return;
  }
  if (const int error = write_all(terminal_.get(), bytes_); error != 0 && write_error_ == 0) {
    write_error_ = error;
  }
  // The terminal has them: a failure to record them (out of memory) must not throw out of the
  // session's teardown. It ends the recording, and the end of the run reports it.
  try {
    if (writer_) {
      writer_->output(Clock::now(), bytes_);
    }
  } catch (const std::bad_alloc&) {
    recording_.note_error(ENOMEM);
  } catch (...) {
    recording_.note_error(EIO);
  }
  bytes_.clear();
}

void RecordingTee::send_last(std::string_view restore) {
  send();
  if (writer_) {
    writer_->finish(Clock::now(), restore);
  }
}

void RecordingTee::resized(TerminalSize size) {
  send();
  if (writer_) {
    writer_->resize(Clock::now(), size.columns, size.rows);
  }
}

}  // namespace donut::view
