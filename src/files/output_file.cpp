// SPDX-License-Identifier: MIT
#include "donut/files/output_file.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "donut/files/write_all.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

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

OutputFile::OutputFile(std::string path, std::string option, std::string_view purpose,
                       Existing existing)
    : path_(std::move(path)), option_(std::move(option)) {
  const std::string named = option_ + " " + in_quotes(path_);
  const auto not_regular = [&](mode_t mode) {
    return InputError(named + " is " + file_kind(mode) + "; name a regular file to write " +
                      std::string(purpose) + " to");
  };
  struct stat status {};
  const bool exists = ::stat(path_.c_str(), &status) == 0;
  if (exists && !S_ISREG(status.st_mode)) {
    throw not_regular(status.st_mode);
  }
  if (existing == Existing::ReplacedAtCommit) {
    // The new file would take the old one's place whoever may write it: refused, as the plain
    // open refuses it, where the user may not (a read-only file). Opened without O_TRUNC, so
    // it is untouched.
    if (exists) {
      const UniqueFd writable(::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
      if (!writable.valid()) {
        throw InputError(named + ": " + std::strerror(errno));
      }
    }
    committed_ = false;
    open_replacement(exists ? status.st_mode : 0);
  }
  if (!fd_.valid()) {
    // O_NONBLOCK: should a FIFO take the file's place after the check, the open fails at once.
    const int emptied = committed_ ? O_TRUNC : 0;
    fd_.reset(::open(path_.c_str(),
                     O_WRONLY | O_CREAT | emptied | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0666));
  }
  if (!fd_.valid()) {
    throw InputError(named + ": " + std::strerror(errno));
  }
  const int checked = ::fstat(fd_.get(), &status);
  const int error = errno;
  if (checked != 0 || !S_ISREG(status.st_mode)) {
    discard_replacement();
    fd_.reset();
    throw checked != 0 ? InputError(named + ": " + std::strerror(error))
                       : not_regular(status.st_mode);
  }
  clear_nonblocking(fd_.get());
}

OutputFile::~OutputFile() {
  discard_replacement();
}

void OutputFile::open_replacement(mode_t existing_mode) {
  // Through a symbolic link to the file it names, which is the one replaced.
  target_ = path_;
  std::error_code unresolved;
  if (std::filesystem::is_symlink(path_, unresolved)) {
    const std::filesystem::path named = std::filesystem::canonical(path_, unresolved);
    if (!unresolved) {
      target_ = named.string();
    }
  }
  const std::filesystem::path target(target_);
  const std::filesystem::path directory = target.has_parent_path() ? target.parent_path() : ".";
  // Hidden, and named after it: .NAME.XXXXXX.
  std::string name = target.filename().string();
  name.insert(0, 1, '.');
  name.append(".XXXXXX");
  std::string pattern = (directory / name).string();
  fd_.reset(::mkostemp(pattern.data(), O_CLOEXEC));
  if (!fd_.valid()) {
    return;  // the directory takes no new file: path_ itself, emptied at the commit
  }
  replacement_ = std::move(pattern);
  // The permissions the file had, or those a file created the usual way would have.
  mode_t mode = existing_mode & 07777;
  if (existing_mode == 0) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd_.get(), mode);
}

void OutputFile::discard_replacement() {
  if (!replacement_.empty()) {
    ::unlink(replacement_.c_str());
    replacement_.clear();
  }
}

void OutputFile::write(std::string_view text) {
  if (!fd_.valid() || error_ != 0) {
    return;
  }
  pending_.append(text);
  if (pending_.size() >= kMostPending) {
    flush();
  }
}

void OutputFile::flush() {
  // Written in place, an existing file keeps its contents until the commit empties it.
  if (!fd_.valid() || error_ != 0 || (!committed_ && replacement_.empty())) {
    return;
  }
  if (room_limit_ >= 0 && kept_ + static_cast<off_t>(pending_.size()) > room_limit_) {
    note_error(EFBIG);  // as the limit would have it, with room left for write_last()
    out_of_room_ = true;
    pending_.clear();
    return;
  }
  if (const int error = write_all(fd_.get(), pending_); error != 0) {
    note_error(error);
    // Back to the end of the last flush, so the file ends with a whole line (a recording
    // stays valid up to its last whole event).
    // (If that fails too, the first error is already the one to report.)
    // And the offset there too: else the crash handler's line would follow a hole of NULs.
    const int cut = ::ftruncate(fd_.get(), kept_);
    static_cast<void>(cut);
    static_cast<void>(::lseek(fd_.get(), kept_, SEEK_SET));
  } else {
    kept_ += static_cast<off_t>(pending_.size());
  }
  pending_.clear();
}

void OutputFile::commit() {
  if (committed_) {
    return;
  }
  committed_ = true;
  if (replacement_.empty() && ::ftruncate(fd_.get(), 0) != 0) {
    note_error(errno);
  }
  flush();
  if (!replacement_.empty()) {
    if (::rename(replacement_.c_str(), target_.c_str()) != 0) {
      note_error(errno);
      discard_replacement();
    }
    replacement_.clear();
  }
}

std::string OutputFile::close(std::string_view lost) {
  if (!fd_.valid()) {
    return {};
  }
  if (!committed_) {  // nothing replaced, nothing written
    discard_replacement();
    fd_.reset();
    return {};
  }
  flush();
  if (fd_.reset() != 0) {
    note_error(errno);
  }
  if (error_ == 0) {
    return {};
  }
  return option_ + " " + in_quotes(path_) + ": " + std::string(lost) + ": " + std::strerror(error_);
}

void OutputFile::keep_room(off_t bytes) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    room_limit_ = std::max<off_t>(0, static_cast<off_t>(limit.rlim_cur) - bytes);
  }
}

void OutputFile::write_last(std::string_view text) {
  if (!out_of_room_) {
    write(text);
    flush();
    return;
  }
  out_of_room_ = false;  // once
  if (write_all(fd_.get(), text) == 0) {
    kept_ += static_cast<off_t>(text.size());
  } else {
    static_cast<void>(::ftruncate(fd_.get(), kept_));
  }
}

void OutputFile::note_error(int error) {
  if (error_ == 0) {
    error_ = error;
  }
}

}  // namespace donut
