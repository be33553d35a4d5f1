// SPDX-License-Identifier: MIT
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

namespace donut {

// Whether two paths name one file: the same file where both exist, else the same path once
// made absolute and the directories that exist resolved (symbolic links, . and ..).
bool same_file(const std::string& a, const std::string& b);

// A file an option names for the interactive run to write into (--frame-log, --record). It is
// opened before the terminal is touched, and refused unless it is, or can be created as, a
// regular file: a FIFO would block the open, a terminal would get the text over the picture. A
// write error does not stop the run; the first one is kept, to be reported after it.
class OutputFile {
 public:
  OutputFile() = default;  // none: writes go nowhere
  // Creates or empties `path`. Throws InputError naming `option` when it is not a regular file
  // or cannot be opened; `purpose` ends the advice ("the frame times" in "name a regular file to
  // write the frame times to").
  OutputFile(std::string path, std::string option, std::string_view purpose);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  bool is_open() const { return fd_ >= 0; }
  // Adds `text` to what goes out at the next flush (or when much has gathered).
  void write(std::string_view text);
  // Sends what was written to the file now, in one write() where the system allows.
  void flush();
  // Flushes and closes; returns what went wrong ("--frame-log 'PATH': " + `lost` + ": " + the
  // first error), empty when everything was written.
  std::string close(std::string_view lost);

 private:
  void note_error(int error);

  std::string path_;
  std::string option_;
  int fd_ = -1;
  std::string pending_;
  int error_ = 0;   // errno of the first write that failed
  off_t kept_ = 0;  // bytes written by the flushes that succeeded
};

}  // namespace donut
