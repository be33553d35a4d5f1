// SPDX-License-Identifier: MIT
#include "donut/view/signals.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "donut/files/asciicast.hpp"
#include "donut/files/write_all.hpp"

namespace donut::view {
namespace {

// The signals whose default action ends the process (SIGQUIT's and SIGXCPU's with a core dump),
// but for SIGKILL, SIGPIPE and SIGXFSZ (main ignores those: a write they would stop fails
// instead, and is reported) and SIGPROF (profilers' own), with the real-time ones.
const std::vector<int>& termination_signals() {
  static const std::vector<int> signals = [] {
    std::vector<int> list = {SIGINT,  SIGTERM, SIGHUP,    SIGQUIT, SIGUSR1,
                             SIGUSR2, SIGALRM, SIGVTALRM, SIGXCPU};
#ifdef __linux__
    list.insert(list.end(), {SIGIO, SIGPWR});  // elsewhere SIGIO is ignored by default
#endif
#ifdef SIGSTKFLT
    list.push_back(SIGSTKFLT);
#endif
    for (int signal = SIGRTMIN; signal <= SIGRTMAX; ++signal) {
      list.push_back(signal);
    }
    return list;
  }();
  return signals;
}

volatile sig_atomic_t g_termination = 0;
volatile sig_atomic_t g_suspend = 0;
volatile sig_atomic_t g_continued = 0;

// What the terminal is sent on a crash, and the recording's last event after its time: in two
// copies, so that they can change while the handler is armed (a resize changes the scroll
// region to reset). The one not in use is rewritten, then made the one in use in one store.
struct CrashRestore {
  std::string bytes;
  std::string recording_tail;
};
std::array<CrashRestore, 2> g_restore;
volatile sig_atomic_t g_restore_in_use = 0;
// Filled before the crash handler is armed, read only by it; as long as the strings are.
termios g_restore_modes{};
int g_restore_fd = STDOUT_FILENO;
std::array<int, 2> g_restore_flags = {-1, -1};  // standard input's, the terminal's output's
// The recording's last event: the restore bytes, at the time of the crash.
volatile sig_atomic_t g_recording_fd = -1;
std::int64_t g_recording_start = 0;  // CLOCK_MONOTONIC, in nanoseconds
// A --record file's replacement not yet renamed into place, removed: empty when none.
std::string g_unlinked;
volatile sig_atomic_t g_restore_armed = 0;

void fill_crash_restore(CrashRestore& restore, const std::string& sequence) {
  restore.bytes = sequence;
  std::string unfinished;  // none: the restore bytes end no sequence half-way
  restore.recording_tail =
      AsciicastWriter::output_event_tail(without_input_modes(sequence, unfinished));
}

// The recording's last line: "[", the time since its start, and the restore bytes' event.
void record_restore() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  std::array<char, kEventTimeSize + 1> line{'['};
  const std::int64_t since = std::int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
  const std::size_t length =
      1 + format_event_time(since - g_recording_start,
                            std::span<char, kEventTimeSize>(line.data() + 1, kEventTimeSize));
  write_all(g_recording_fd, std::string_view(line.data(), length));
  write_all(g_recording_fd, g_restore[static_cast<std::size_t>(g_restore_in_use)].recording_tail);
}

// Handlers with C language linkage, as sigaction expects; static, for this file alone.
extern "C" {
static void on_termination(int signal) {
  g_termination = signal;
}
static void on_first_termination(int signal) {
  if (g_termination == 0) {
    g_termination = signal;
  }
}
static void on_suspend(int /*signal*/) {
  g_suspend = 1;
}
static void on_continue(int /*signal*/) {
  g_continued = 1;
}

static void on_crash(int signal) {
  if (g_restore_armed != 0) {
    write_all(g_restore_fd, g_restore[static_cast<std::size_t>(g_restore_in_use)].bytes);
    if (g_recording_fd >= 0) {
      record_restore();
    }
    if (!g_unlinked.empty()) {
      ::unlink(g_unlinked.c_str());
    }
    ::tcsetattr(STDIN_FILENO, TCSANOW, &g_restore_modes);
    const std::array<int, 2> terminal = {STDIN_FILENO, g_restore_fd};
    for (std::size_t stream = 0; stream < terminal.size(); ++stream) {
      if (g_restore_flags[stream] >= 0) {
        ::fcntl(terminal[stream], F_SETFL, g_restore_flags[stream]);
      }
    }
  }
  // SA_RESETHAND put the default action back; SA_NODEFER lets this raise land at once.
  ::raise(signal);
}
}  // extern "C"

void install(int signal, void (*handler)(int), int flags) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = flags;
  ::sigaction(signal, &action, nullptr);
}

// Whether `signal` still has its default action: nobody ignores or handles it.
bool at_default(int signal) {
  struct sigaction current {};
  ::sigaction(signal, nullptr, &current);
  return (current.sa_flags & SA_SIGINFO) == 0 && current.sa_handler == SIG_DFL;
}

// Back to the default action, where `ours` is still the handler (not where it was left alone).
void restore_default_if_ours(int signal, void (*ours)(int)) {
  struct sigaction current {};
  ::sigaction(signal, nullptr, &current);
  if (current.sa_handler == ours) {
    install(signal, SIG_DFL, 0);
  }
}

}  // namespace

SignalHandlers::SignalHandlers() {
  g_termination = 0;
  g_suspend = 0;
  g_continued = 0;
  sigemptyset(&blocked_);
  for (int signal : termination_signals()) {
    sigaddset(&blocked_, signal);
  }
  sigaddset(&blocked_, SIGTSTP);
  sigaddset(&blocked_, SIGCONT);
  sigaddset(&blocked_, SIGWINCH);
  ::sigprocmask(SIG_BLOCK, &blocked_, &previous_mask_);
  wait_mask_ = previous_mask_;
  for (int signal : termination_signals()) {
    sigdelset(&wait_mask_, signal);
  }
  sigdelset(&wait_mask_, SIGTSTP);
  sigdelset(&wait_mask_, SIGCONT);
  sigdelset(&wait_mask_, SIGWINCH);

  // No SA_RESTART: a signal must wake the wait. Only signals left at their default are taken:
  // one ignored by whoever started us (nohup, for one) stays ignored, one that a library in this
  // process handles (a profiler's timer) stays its.
  for (int signal : termination_signals()) {
    if (at_default(signal)) {
      install(signal, on_termination, 0);
    }
  }
  install(SIGTSTP, on_suspend, 0);
  install(SIGCONT, on_continue, 0);
  for (int signal : kCrashSignals) {
    if (at_default(signal)) {
      install(signal, on_crash, static_cast<int>(SA_RESETHAND | SA_NODEFER));
    }
  }
}

SignalHandlers::~SignalHandlers() {
  clear_crash_restore();
  for (int signal : termination_signals()) {
    restore_default_if_ours(signal, on_termination);
  }
  install(SIGTSTP, SIG_DFL, 0);
  install(SIGCONT, SIG_DFL, 0);
  for (int signal : kCrashSignals) {
    restore_default_if_ours(signal, on_crash);
  }
  // Leave termination signals blocked: the caller may still reraise() one that arrived.
  sigset_t restore = previous_mask_;
  if (g_termination != 0) {
    sigaddset(&restore, g_termination);
  }
  ::sigprocmask(SIG_SETMASK, &restore, nullptr);
}

int SignalHandlers::termination() {
  return g_termination;
}

void SignalHandlers::notice_pending(bool terminal_hung_up) {
  sigset_t pending;
  sigemptyset(&pending);
  ::sigpending(&pending);
  for (int signal : termination_signals()) {
    if (g_termination == 0 && sigismember(&pending, signal) == 1) {
      g_termination = signal;
    }
  }
  if (g_termination == 0 && terminal_hung_up) {
    g_termination = SIGHUP;
  }
}

bool SignalHandlers::take_suspend() {
  const bool requested = g_suspend != 0;
  g_suspend = 0;
  return requested;
}

bool SignalHandlers::take_continued() {
  const bool continued = g_continued != 0;
  g_continued = 0;
  return continued;
}

void SignalHandlers::stop_process() {
  install(SIGTSTP, SIG_DFL, 0);
  sigset_t only_stop;
  sigemptyset(&only_stop);
  sigaddset(&only_stop, SIGTSTP);
  ::raise(SIGTSTP);  // pending while blocked: unblocking delivers it and stops us here
  ::sigprocmask(SIG_UNBLOCK, &only_stop, nullptr);
  ::sigprocmask(SIG_BLOCK, &only_stop, nullptr);
  install(SIGTSTP, on_suspend, 0);
  g_suspend = 0;
}

void SignalHandlers::set_crash_restore(const std::string& sequence, const termios& modes,
                                       int terminal_fd) {
  g_restore_armed = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  fill_crash_restore(g_restore[static_cast<std::size_t>(g_restore_in_use)], sequence);
  g_restore_modes = modes;
  g_restore_fd = terminal_fd;
  std::atomic_signal_fence(std::memory_order_seq_cst);  // all in place before the handler may look
  g_restore_armed = 1;
}

void SignalHandlers::update_crash_restore(const std::string& sequence) {
  const sig_atomic_t spare = 1 - g_restore_in_use;
  fill_crash_restore(g_restore[static_cast<std::size_t>(spare)], sequence);
  std::atomic_signal_fence(std::memory_order_seq_cst);  // all in place before the handler may look
  g_restore_in_use = spare;
}

void SignalHandlers::set_crash_descriptor_flags(int input_flags, int output_flags) {
  // Rewritten while the restore may be armed (after a stop): disarmed meanwhile, so the handler
  // never reads half of it.
  const sig_atomic_t armed = g_restore_armed;
  g_restore_armed = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_restore_flags = {input_flags, output_flags};
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_restore_armed = armed;
}

void SignalHandlers::set_crash_unlink(const std::string& path) {
  const sig_atomic_t armed = g_restore_armed;
  g_restore_armed = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_unlinked = path;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_restore_armed = armed;
}

void SignalHandlers::set_crash_recording(int fd, std::chrono::steady_clock::time_point start) {
  g_recording_fd = -1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  // steady_clock is CLOCK_MONOTONIC, which is what the handler can ask for.
  g_recording_start =
      std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count();
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_recording_fd = fd;
}

void SignalHandlers::clear_crash_restore() {
  g_restore_armed = 0;
  g_recording_fd = -1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_restore_flags = {-1, -1};
  g_unlinked.clear();
}

void SignalHandlers::reraise(int signal) {
  install(signal, SIG_DFL, 0);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal);
  ::raise(signal);
  ::sigprocmask(SIG_UNBLOCK, &only, nullptr);
  // Not reached for signals whose default is to terminate.
  std::_Exit(128 + signal);
}

TerminationWatch::TerminationWatch() {
  g_termination = 0;
  for (int signal : termination_signals()) {
    // One ignored by whoever started us (nohup) stays ignored. The first one interrupts a write
    // that a stopped terminal (Ctrl-S) holds up, and puts the default back, so another ends the
    // program whatever it is doing.
    if (at_default(signal)) {
      install(signal, on_first_termination, static_cast<int>(SA_RESETHAND));
    }
  }
}

TerminationWatch::~TerminationWatch() {
  for (int signal : termination_signals()) {
    restore_default_if_ours(signal, on_first_termination);
  }
}

const volatile sig_atomic_t* TerminationWatch::arrived() {
  return &g_termination;
}

}  // namespace donut::view
