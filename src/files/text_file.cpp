// SPDX-License-Identifier: MIT
#include "donut/files/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "donut/files/unique_fd.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

namespace donut {

std::string read_small_file(const std::filesystem::path& path, std::size_t max_bytes,
                            const std::string& what) {
  const std::string named = what + " " + in_quotes(path.string());
  // O_NONBLOCK so that a FIFO without a writer cannot hang us before the type check.
  const UniqueFd file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (!file.valid()) {
    throw InputError(named + ": " + std::strerror(errno));
  }
  struct stat status {};
  if (::fstat(file.get(), &status) != 0) {
    throw InputError(named + ": " + std::strerror(errno));
  }
  if (S_ISDIR(status.st_mode)) {
    throw InputError(named + " is a directory, not a file");
  }
  if (!S_ISREG(status.st_mode)) {
    throw InputError(named + " is not a regular file");
  }
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(file.get(), buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw InputError(named + " cannot be read: " + std::strerror(errno));
    }
    if (got == 0) {
      return text;
    }
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > max_bytes) {
      throw InputError(named + " is larger than " + std::to_string(max_bytes / 1024) +
                       " KiB; is it the right file?");
    }
  }
}

std::vector<std::string_view> text_lines(std::string_view text) {
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    lines.push_back(line);
  }
  return lines;
}

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace donut
