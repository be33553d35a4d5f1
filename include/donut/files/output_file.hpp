// SPDX-License-Identifier: MIT
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

#include "donut/files/unique_fd.hpp"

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
  // What becomes of a file that `path` names already.
  enum class Existing {
    Emptied,  // at once
    // Kept as it is until commit(): what is written goes to a new file beside it, renamed over
    // it by commit(); a run that never commits leaves it untouched and the new file removed.
    // (Where its directory takes no new file, the file itself is written, emptied by commit().)
    ReplacedAtCommit,
  };

  OutputFile() = default;  // none: writes go nowhere
  // Creates or empties `path`. Throws InputError naming `option` when it is not a regular file
  // or cannot be opened; `purpose` ends the advice ("the frame times" in "name a regular file to
  // write the frame times to").
  OutputFile(std::string path, std::string option, std::string_view purpose,
             Existing existing = Existing::Emptied);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  bool is_open() const { return fd_.valid(); }
  // The descriptor written to (for a crash handler's last line), -1 when none.
  int fd() const { return fd_.get(); }
  // Adds `text` to what goes out at the next flush (or when much has gathered).
  void write(std::string_view text);
  // Sends what was written to the file now, in one write() where the system allows (a
  // ReplacedAtCommit file written in place keeps it until commit()).
  void flush();
  // ReplacedAtCommit: the file written takes the place of the one at `path`, and what was
  // written goes out. Once; nothing for an Emptied file.
  void commit();
  // Flushes and closes; returns what went wrong ("--frame-log 'PATH': " + `lost` + ": " + the
  // first error), empty when everything was written.
  std::string close(std::string_view lost);
  // Keeps `error` (an errno) as the first, unless one came before: nothing more is written, and
  // close() reports it.
  void note_error(int error);
  // Keeps `bytes` of the file size limit (ulimit -f), if there is one, for write_last(): a flush
  // that would leave less is refused as the limit would refuse it (EFBIG, nothing of it
  // written), so the file ends with the last whole text flushed.
  void keep_room(off_t bytes);
  // Whether a flush was refused for the room kept.
  bool out_of_room() const { return out_of_room_; }
  // `text` written now, into the room kept where a flush was refused for it (a recording's
  // last event): once, and it must fit.
  void write_last(std::string_view text);
  // ReplacedAtCommit: the new file's path until commit() renames it, empty when none (for a
  // crash handler to remove).
  const std::string& replacement_path() const { return replacement_; }

 private:
  // ReplacedAtCommit: opens a new file beside `path_` with the permissions of the file there
  // (`existing_mode`, 0 for none); leaves fd_ closed where the directory takes no new file.
  void open_replacement(mode_t existing_mode);
  // The new file, removed where it never replaced the old one.
  void discard_replacement();

  std::string path_;
  std::string option_;
  UniqueFd fd_;
  bool committed_ = true;    // false: a ReplacedAtCommit file before commit()
  std::string replacement_;  // the new file's path until it is renamed, empty when none
  std::string target_;       // the file it replaces: path_, or the file a symbolic link names
  std::string pending_;
  int error_ = 0;             // errno of the first write that failed
  off_t kept_ = 0;            // bytes written by the flushes that succeeded
  off_t room_limit_ = -1;     // the most the flushes may fill (keep_room), -1: no limit
  bool out_of_room_ = false;  // a flush was refused for it
};

}  // namespace donut
