// SPDX-License-Identifier: MIT
#include "donut/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "donut/input_error.hpp"
#include "donut/printable.hpp"

namespace donut {
namespace {

// Beyond this much unflushed text, write() sends it on.
constexpr std::size_t kMostPending = std::size_t{64} * 1024;

const char* file_kind(mode_t mode) {
  return S_ISDIR(mode)    ? "a directory"
         : S_ISFIFO(mode) ? "a FIFO"
         : S_ISCHR(mode)  ? "a character device"
         : S_ISBLK(mode)  ? "a block device"
         : S_ISSOCK(mode) ? "a socket"
                          : "not a regular file";
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  if (std::filesystem::equivalent(a, b, error)) {
    return true;
  }
  const auto resolved = [](const std::string& path) {
    std::error_code unresolved;
    const std::filesystem::path absolute = std::filesystem::absolute(path, unresolved);
    const std::filesystem::path full =
        unresolved ? absolute : std::filesystem::weakly_canonical(absolute, unresolved);
    return unresolved ? std::filesystem::path(path).lexically_normal() : full;
  };
  return resolved(a) == resolved(b);
}

OutputFile::OutputFile(std::string path, std::string option, std::string_view purpose)
    : path_(std::move(path)), option_(std::move(option)) {
  const std::string named = option_ + " " + in_quotes(path_);
  const auto not_regular = [&](mode_t mode) {
    return InputError(named + " is " + file_kind(mode) + "; name a regular file to write " +
                      std::string(purpose) + " to");
  };
  struct stat status {};
  if (::stat(path_.c_str(), &status) == 0 && !S_ISREG(status.st_mode)) {
    throw not_regular(status.st_mode);
  }
  // O_NONBLOCK: should a FIFO take the file's place after the check, the open fails at once.
  fd_ =
      ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw InputError(named + ": " + std::strerror(errno));
  }
  const int checked = ::fstat(fd_, &status);
  const int error = errno;
  if (checked != 0 || !S_ISREG(status.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw checked != 0 ? InputError(named + ": " + std::strerror(error))
                       : not_regular(status.st_mode);
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0 || error_ != 0) {
    return;
  }
  pending_.append(text);
  if (pending_.size() >= kMostPending) {
    flush();
  }
}

void OutputFile::flush() {
  std::size_t done = 0;
  while (fd_ >= 0 && error_ == 0 && done < pending_.size()) {
    const ssize_t written = ::write(fd_, pending_.data() + done, pending_.size() - done);
    if (written > 0) {
      done += static_cast<std::size_t>(written);
    } else if (written == 0 || errno != EINTR) {
      note_error(written == 0 ? EIO : errno);
      // Back to the end of the last flush, so the file ends with a whole line (a recording
      // stays valid up to its last whole event).
      // (If that fails too, the first error is already the one to report.)
      const int cut = ::ftruncate(fd_, kept_);
      static_cast<void>(cut);
    }
  }
  if (error_ == 0) {
    kept_ += static_cast<off_t>(done);
  }
  pending_.clear();
}

std::string OutputFile::close(std::string_view lost) {
  if (fd_ < 0) {
    return {};
  }
  flush();
  if (::close(fd_) != 0) {
    note_error(errno);
  }
  fd_ = -1;
  if (error_ == 0) {
    return {};
  }
  return option_ + " " + in_quotes(path_) + ": " + std::string(lost) + ": " + std::strerror(error_);
}

void OutputFile::note_error(int error) {
  if (error_ == 0) {
    error_ = error;
  }
}

}  // namespace donut
