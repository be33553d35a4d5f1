// SPDX-License-Identifier: MIT
#pragma once

#include <signal.h>
#include <termios.h>

#include <array>
#include <chrono>
#include <string>

namespace donut::view {

// The signals a fault raises in the thread that faults, which the crash handler takes.
inline constexpr std::array kCrashSignals = {SIGSEGV, SIGABRT, SIGFPE, SIGBUS,
                                             SIGILL,  SIGSYS,  SIGTRAP};

// Signal handling for the interactive session. Handlers only record what arrived; the loop acts.
// Termination (INT, TERM, HUP, QUIT, USR1, USR2, ALRM and every other signal whose default ends
// the process, the real-time ones included; see signals.cpp), suspend (TSTP) and continue (CONT)
// are blocked except while the loop waits in ppoll with wait_mask(), so none can slip in between
// check and wait. Crash signals (SEGV, ABRT, FPE, BUS, ILL, SYS, TRAP) write the saved restore
// sequence (and, with --record, add it to the recording as its last event, or remove the
// recording's new file before its first frame), reset the tty modes and descriptor flags and
// re-raise with the default action: that much is async-signal-safe, curses is not. Only signals
// at their default action are taken over.
class SignalHandlers {
 public:
  SignalHandlers();
  SignalHandlers(const SignalHandlers&) = delete;
  SignalHandlers& operator=(const SignalHandlers&) = delete;
  ~SignalHandlers();

  const sigset_t& wait_mask() const { return wait_mask_; }

  // The termination signal that arrived, or 0.
  static int termination();
  // A termination signal can be pending but undelivered when ppoll returns at once (a hung-up
  // terminal is always readable); this notices it, and treats a hang-up seen on stdin as SIGHUP.
  static void notice_pending(bool terminal_hung_up);
  // Whether Ctrl-Z or SIGCONT arrived since the last call.
  static bool take_suspend();
  static bool take_continued();

  // Stops the process the default way; returns once it is continued.
  void stop_process();

  // What the crash handler restores: bytes for the terminal (written to `terminal_fd`) and the
  // tty modes from before.
  static void set_crash_restore(const std::string& sequence, const termios& modes, int terminal_fd);
  // Where the terminal changed (a resize): the bytes the crash handler writes from now on, and
  // the recording's last event. Safe while armed: the handler sees the old ones or the new.
  static void update_crash_restore(const std::string& sequence);
  // And the descriptor flags standard input and the terminal's output had (O_NONBLOCK, say),
  // -1 for none.
  static void set_crash_descriptor_flags(int input_flags, int output_flags);
  // And, with --record (after set_crash_restore): the recording's last event, written to
  // `fd`, is the restore sequence (as a recording keeps it), timed from `start`.
  static void set_crash_recording(int fd, std::chrono::steady_clock::time_point start);
  // And a file the crash removes (a --record file's replacement, before it takes the old one's
  // place), empty for none.
  static void set_crash_unlink(const std::string& path);
  static void clear_crash_restore();

  // After the terminal is restored: dies of `signal` as if it had never been caught.
  [[noreturn]] static void reraise(int signal);

 private:
  sigset_t blocked_{};
  sigset_t previous_mask_{};
  sigset_t wait_mask_{};
};

// For a run without a curses session (--benchmark's progress line): every termination signal
// still at its default action records the first that arrived, unblocked, and goes back to its
// default; the destructor puts the others back. Crash and suspend signals keep their defaults.
class TerminationWatch {
 public:
  TerminationWatch();
  TerminationWatch(const TerminationWatch&) = delete;
  TerminationWatch& operator=(const TerminationWatch&) = delete;
  ~TerminationWatch();

  // The signal that arrived, or 0; set by the handler, for a loop to look at.
  static const volatile sig_atomic_t* arrived();
};

}  // namespace donut::view
