// SPDX-License-Identifier: MIT
#include "donut/view/terminal.hpp"

#include <curses.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "donut/files/unique_fd.hpp"
#include "donut/files/write_all.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/text/unicode_locale.hpp"
#include "donut/view/recording.hpp"
#include "donut/view/screen.hpp"
#include "donut/view/terminfo.hpp"

namespace donut::view {
namespace {

// Ctrl-S would stop the terminal's output (XON/XOFF) and with it the program, which then waits in
// write() and no longer sees q. Turned off in the modes curses keeps as "program mode", so every
// return to full screen brings it back off and endwin() restores the user's setting.
void disable_flow_control() {
  termios modes{};
  if (::tcgetattr(STDIN_FILENO, &modes) == 0) {
    modes.c_iflag &= ~static_cast<tcflag_t>(IXON);
    ::tcsetattr(STDIN_FILENO, TCSANOW, &modes);
    def_prog_mode();
  }
}

// Input is read byte by byte with curses' keypad mode off and decoded in the core
// (InputDecoder), not by curses: keypad mode passes a sequence it does not know on byte by byte
// (a terminal's reply, an OSC colour report, a long CSI would read as keys), knows mouse reports
// only in the one form terminfo's kmous names (X10 for tmux-256color, so an SGR report reads as
// keys) and only while its mouse mask is on, and until it has switched the terminal to keypad
// transmit mode the cursor keys come in a form it does not know. Curses keeps the screen and
// SIGWINCH: getch() hands over KEY_RESIZE between the bytes.

// An escape sequence begun is sent in one piece: when the input goes quiet this long before its
// end (or the escape delay, if that is longer), what came is dropped.
constexpr auto kUnfinishedSequenceWait = std::chrono::milliseconds(200);
// A sequence so dropped (stalled) swallows the bytes that continue it, a mouse report's tail
// delayed by a slow link, until the input has been quiet this long since its last byte; a key
// typed after that is a key, whatever it is.
constexpr auto kStalledSequenceMemory = std::chrono::seconds(2);

// xterm's mouse modes: button-event tracking (presses, releases, motion with a button held) in
// SGR form (no limit at 223 columns; X10 reports are read too). Off: every tracking mode and the
// SGR form, whichever a terminal took.
constexpr std::string_view kMouseOn = "\033[?1002h\033[?1006h";
constexpr std::string_view kMouseOff = "\033[?1006l\033[?1003l\033[?1002l\033[?1000l";
// Bracketed paste (xterm's mode 2004; terminals without it ignore it): the terminal marks pasted
// text, which the decoder ignores, so that a paste is no keystrokes.
constexpr std::string_view kPasteOn = "\033[?2004h";
constexpr std::string_view kPasteOff = "\033[?2004l";
// DECRQM for synchronized updates (DEC private mode 2026): a terminal that has them answers
// CSI ? 2026 ; 1 (or 2) $ y, which the decoder reads as a ModeReport; one that does not, nothing
// or 0 or 4. Nothing waits for the answer: until it comes, terminfo's Sync alone decides.
constexpr int kSynchronizedUpdates = 2026;
// Inside a save and restore of the cursor, then erased to the line's end: a terminal that takes
// CSI ? 2026 $ for a whole sequence and p for text (the Linux console, pyte) prints a p there,
// which goes again; the screen is blank then.
constexpr std::string_view kAskSynchronizedUpdates = "\0337\033[?2026$p\0338\033[K";
// A paste whose end marker never comes is over when the input has been quiet this long.
constexpr auto kUnterminatedPasteWait = std::chrono::seconds(2);

// Whether the terminal's terminfo entry says it reports the mouse (xterm's protocol).
bool terminal_has_mouse() {
  return !terminfo_string("kmous").empty() || !terminfo_string("XM").empty();
}

// The keys the terminal sends as sequences of its own, as its terminfo entry names them.
std::vector<TerminalKey> terminfo_keys() {
  const std::pair<const char*, KeyCode> kNames[] = {{"kcuu1", key::kUp},     {"kcud1", key::kDown},
                                                    {"kcub1", key::kLeft},   {"kcuf1", key::kRight},
                                                    {"kcbt", key::kBackTab}, {"kf1", key::kF1}};
  std::vector<TerminalKey> keys;
  for (const auto& [name, code] : kNames) {
    keys.push_back({terminfo_string(name), code});
  }
  return keys;
}

// Straight to standard output, past curses' buffer (empty between updates): a switch of the
// terminal's modes, not part of the picture. Standard output, not the terminal: under --record
// it is the pipe, so that the recording (which leaves these switches out) sees them in order.
// Returns 0 or the errno that stopped it.
int write_to_output(std::string_view bytes) {
  return write_all(STDOUT_FILENO, bytes);
}

// The size the terminal at `fd` reports, none when it reports none (a serial line, a pty nobody
// gave a size).
std::optional<TerminalSize> reported_size(int fd) {
  winsize size{};
  if (::ioctl(fd, TIOCGWINSZ, &size) != 0 || size.ws_row == 0 || size.ws_col == 0) {
    return std::nullopt;
  }
  return TerminalSize{size.ws_col, size.ws_row};
}

// curses takes its size from LINES and COLUMNS over the terminal's own (use_env, its default), at
// the start and at every SIGWINCH: there, the size it is to draw in. A side given as 0 is left to
// curses (the terminal's description).
void tell_curses_size(TerminalSize size) {
  if (size.rows > 0) {
    ::setenv("LINES", std::to_string(size.rows).c_str(), 1);
  }
  if (size.columns > 0) {
    ::setenv("COLUMNS", std::to_string(size.columns).c_str(), 1);
  }
}

// endwin(), its bytes unseen: standard output is /dev/null meanwhile (as far as it can be made
// so; else they are seen).
void endwin_unseen() {
  const UniqueFd null(::open("/dev/null", O_WRONLY | O_CLOEXEC));
  const UniqueFd output(null.valid() ? ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3) : -1);
  const bool hidden = output.valid() && ::dup2(null.get(), STDOUT_FILENO) >= 0;
  endwin();
  if (hidden) {
    ::dup2(output.get(), STDOUT_FILENO);
  }
}

// The input as it comes, byte by byte and without waiting; no cursor to keep.
void set_input_and_output_modes() {
  cbreak();
  noecho();
  nonl();
  disable_flow_control();
  nodelay(stdscr, TRUE);
  keypad(stdscr, FALSE);  // the bytes as they come (see InputDecoder)
  leaveok(stdscr, TRUE);
  // No typeahead check during updates: it polls and flushes every few lines, and our frames are
  // small enough to finish before a key needs an answer.
  typeahead(-1);
}

}  // namespace

TerminalSession::TerminalSession(SignalHandlers& signals, bool mouse, OutputFile* recording)
    : signals_(signals), terminal_copy_(::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3)) {
  termios modes{};
  ::tcgetattr(STDIN_FILENO, &modes);
  const int escape_delay = escape_delay_ms();
  const TerminalType type = terminal_type();
  direct_colour_missing_ = type.direct_missing;
  // The size curses is told: the terminal's own where it reports one, over LINES and COLUMNS,
  // which a shell may have exported at another size (curses would draw in that many rows, ignore
  // resizes and leave its scroll region set); else theirs. At most drawn_size(): curses
  // allocates its screens at the size it is told. Asked before a recording's tee takes standard
  // output's place.
  const std::optional<TerminalSize> reported = reported_size(STDOUT_FILENO);
  claimed_ = reported.value_or(
      TerminalSize{positive_environment_number("COLUMNS"), positive_environment_number("LINES")});
  tell_curses_size(drawn_size(claimed_));
  if (recording != nullptr) {
    recording_ = recording;
    tee_ = std::make_unique<RecordingTee>(*recording);
  }
  start_curses(type.name);
  // From here curses has the terminal: anything that throws leaves it as the destructor would.
  try {
    set_term(curses_);
    // ncurses flushes after every cursor move until the first endwin() (its state is "initial"
    // until then), which splits each frame into dozens of writes; one round trip ends that, here
    // and at the refresh() below. Unseen: the terminal would enter the alternate screen (which
    // newterm queued and the first flush would send), leave it and enter it again, a flash in
    // some terminals; refresh() sends all of it again.
    endwin_unseen();
    set_escdelay(escape_delay);  // after newterm, which reads ESCDELAY its own way
    mouse_ = mouse && terminal_has_mouse();
    decoder_ = InputDecoder(terminfo_keys(), unicode_locale());
    escape_delay_ = std::chrono::milliseconds(get_escdelay());
    if (tee_) {
      recorded_size_ = size();
      tee_->start(recorded_size_);
    }
    // What the crash handler writes (see crash_restore_sequence).
    SignalHandlers::set_crash_restore(crash_restore_sequence(), modes, terminal_fd());
    SignalHandlers::set_crash_descriptor_flags(blocking_.input_flags(), blocking_.output_flags());
    if (recording_ != nullptr) {
      // A crash before the first frame leaves the old file: not the new one beside it too.
      SignalHandlers::set_crash_unlink(recording_->replacement_path());
    }
    set_input_and_output_modes();
    // Enter the alternate screen before hiding the cursor: tmux otherwise keeps it hidden on exit.
    refresh();
    curs_set(0);
    switch_input_modes(true);
    screen_.start();
    ask_for_synchronized_updates();
    send_output();
  } catch (...) {
    leave_full_screen();
    throw;
  }
}

void TerminalSession::start_curses(const std::string& name) {
  // curses reads the terminal's description from a file; without a descriptor left for it,
  // it would only say the terminal is unknown.
  if (const UniqueFd probe(::open("/dev/null", O_RDONLY | O_CLOEXEC));
      !probe.valid() && (errno == EMFILE || errno == ENFILE)) {
    throw SystemError("cannot start curses: " + std::string(std::strerror(errno)) +
                      " (see ulimit -n)");
  }
  errno = 0;
  curses_ = newterm(name.empty() ? nullptr : name.c_str(), stdout, stdin);
  if (curses_ == nullptr) {
    if (errno == ENOMEM) {  // the terminal type was found usable before
      throw SystemError(out_of_memory("starting curses", drawn_size(claimed_)));
    }
    throw InputError(
        "cannot start curses on this terminal; check TERM (and LINES and COLUMNS, "
        "if set), or use --dump");
  }
}

TerminalSession::~TerminalSession() {
  leave_full_screen();
}

void TerminalSession::end() {
  leave_full_screen();
}

void TerminalSession::leave_full_screen() {
  if (curses_ == nullptr) {
    return;  // left already
  }
  // What the recording ends with where the file size limit stopped it: asked while curses can.
  const std::string restore = tee_ ? crash_restore_sequence() : std::string();
  curs_set(1);
  switch_input_modes(false);
  restore_scroll_region();
  endwin();
  delscreen(curses_);
  curses_ = nullptr;
  if (tee_) {
    tee_->send_last(restore);  // the last bytes out
    note_write_error(tee_->write_error());
  }
  // Only once endwin()'s bytes are on the terminal (under --record they wait in the pipe until
  // send()), and before the terminal's descriptor closes with the tee.
  SignalHandlers::clear_crash_restore();
  tee_.reset();  // standard output back
  blocking_.put_back(STDOUT_FILENO);
}

void TerminalSession::note_write_error(int error) {
  if (write_error_ == 0) {
    write_error_ = error;
  }
}

int TerminalSession::terminal_fd() const {
  if (tee_) {
    return tee_->terminal_fd();
  }
  return terminal_copy_.valid() ? terminal_copy_.get() : STDOUT_FILENO;
}

void TerminalSession::follow_terminal_size() {
  const std::optional<TerminalSize> reported = reported_size(terminal_fd());
  if (!reported) {
    return;
  }
  const bool resized = *reported != claimed_;
  claimed_ = *reported;
  const TerminalSize drawn = drawn_size(claimed_);
  if (drawn != size()) {
    tell_curses_size(drawn);
    if (resizeterm(drawn.rows, drawn.columns) == ERR) {
      throw SystemError(out_of_memory("resizing the screen", drawn));
    }
  }
  if (resized) {
    SignalHandlers::update_crash_restore(crash_restore_sequence());  // the scroll region's
  }
}

std::string TerminalSession::crash_restore_sequence() const {
  // Leave the alternate screen, normal cursor and attributes, no mouse reports, no bracketed
  // paste, the scroll region over the whole screen (where the screen drawn is not all of it).
  return without_padding(terminfo_string("sgr0") + terminfo_string("op") +
                         terminfo_string("cnorm")) +
         std::string(mouse_ ? kMouseOff : "") + std::string(kPasteOff) + scroll_region_reset() +
         without_padding(terminfo_string("rmkx") + terminfo_string("rmcup"));
}

std::string TerminalSession::scroll_region_reset() const {
  const std::optional<TerminalSize> reported = reported_size(terminal_fd());
  if (reported && reported->rows == LINES) {
    return {};
  }
  return whole_screen_scroll_region(reported ? reported->rows : 0);
}

void TerminalSession::restore_scroll_region() {
  // Written at once, as the input modes are: putp() went through stdio, whose buffer reached the
  // terminal only at exit, after the alternate screen was left, and moved the shell's cursor home.
  if (const std::string bytes = scroll_region_reset(); !bytes.empty()) {
    note_write_error(write_to_output(bytes));
  }
}

std::string TerminalSession::out_of_memory(std::string_view doing, TerminalSize drawn) const {
  std::string message = "out of memory " + std::string(doing);
  if (claimed_.columns > 0 && claimed_.rows > 0) {
    message += " at " + size_text(claimed_);
    if (drawn != claimed_) {
      message += " (drawn in " + size_text(drawn) + ")";
    }
  }
  message += "; make the terminal smaller, or raise ulimit -v";
  if (rlimit limit{}; ::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    message += " (now " + std::to_string(limit.rlim_cur / 1024) + ")";
  }
  return message;
}

TerminalSize TerminalSession::size() const {
  int rows = 0;
  int columns = 0;
  getmaxyx(stdscr, rows, columns);
  return {columns, rows};
}

bool TerminalSession::wait(std::optional<Clock::time_point> deadline) {
  send_output();  // the frame just drawn
  const auto settle = pending_input_deadline();
  const bool settling = settle && (!deadline || *settle < *deadline);
  if (settling) {
    deadline = settle;
  }
  timespec timeout{};
  timespec* limit = nullptr;
  if (deadline) {
    const auto left = std::max(Clock::duration::zero(), *deadline - Clock::now());
    const auto nanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    // The count is a long, as time_t and tv_nsec are on Linux: no cast needed.
    timeout.tv_sec = nanoseconds / 1'000'000'000;
    timeout.tv_nsec = nanoseconds % 1'000'000'000;
    limit = &timeout;
  }
  pollfd input{STDIN_FILENO, POLLIN, 0};
  const int ready = ::ppoll(&input, 1, limit, &signals_.wait_mask());
  if (ready == 0) {
    return settling;  // a signal would have cut the wait short; read_event() settles the input
  }
  SignalHandlers::notice_pending(ready > 0 &&
                                 (input.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0);
  return true;
}

std::optional<InputEvent> TerminalSession::read_event() {
  // SIGWINCH comes only while wait() sleeps, and getch() is where curses takes the new size.
  follow_terminal_size();
  for (;;) {
    if (auto event = decoder_.take()) {
      // The answer to start-up's question (see ask_for_synchronized_updates), not for the loop.
      if (const auto* report = std::get_if<ModeReport>(&*event)) {
        if (report->mode == kSynchronizedUpdates) {
          screen_.take_synchronized_updates(report->setting == 1 || report->setting == 2);
        }
        continue;
      }
      return event;
    }
    errno = 0;
    const int code = getch();
    if (code == ERR) {
      // No input, or a read() that failed: stdin not open for reading (EBADF), a terminal that
      // went away (EIO). ppoll keeps calling such a descriptor readable: the loop would spin.
      if (errno == EBADF || errno == EIO) {
        read_error_ = errno;
        return std::nullopt;
      }
      if (const auto settle = pending_input_deadline(); settle && Clock::now() >= *settle) {
        decoder_.expire();
        return decoder_.take();
      }
      return std::nullopt;
    }
    if (code == KEY_RESIZE) {
      return Resize{};
    }
    if (code >= 0 && code <= 0xFF) {
      const auto now = Clock::now();
      // A stall is forgotten by the time of the byte after it: exact, and no wake-up for it.
      if (decoder_.pending() == InputDecoder::Pending::Stalled &&
          now - last_byte_ >= kStalledSequenceMemory) {
        decoder_.expire();
      }
      last_byte_ = now;
      decoder_.feed(static_cast<unsigned char>(code), now);
    }
  }
}

std::optional<TerminalSession::Clock::time_point> TerminalSession::pending_input_deadline() const {
  switch (decoder_.pending()) {
    case InputDecoder::Pending::Nothing:
    case InputDecoder::Pending::Stalled: return std::nullopt;  // read_event() forgets it lazily
    case InputDecoder::Pending::Escape: return last_byte_ + escape_delay_;
    case InputDecoder::Pending::Sequence:
      return last_byte_ + std::max<Clock::duration>(escape_delay_, kUnfinishedSequenceWait);
    case InputDecoder::Pending::Paste:
      return last_byte_ + std::max<Clock::duration>(escape_delay_, kUnterminatedPasteWait);
  }
  return std::nullopt;
}

void TerminalSession::ask_for_synchronized_updates() {
  note_write_error(write_to_output(kAskSynchronizedUpdates));
}

void TerminalSession::switch_input_modes(bool on) {
  if (mouse_) {
    note_write_error(write_to_output(on ? kMouseOn : kMouseOff));
  }
  note_write_error(write_to_output(on ? kPasteOn : kPasteOff));
}

void TerminalSession::suspend() {
  curs_set(1);
  switch_input_modes(false);
  restore_scroll_region();
  endwin();
  send_output();
  blocking_.put_back(terminal_fd());
  signals_.stop_process();
  resume_after_stop();
}

void TerminalSession::resume_after_stop() {
  blocking_.take(terminal_fd());  // what a program run meanwhile left, put back at the end
  SignalHandlers::set_crash_descriptor_flags(blocking_.input_flags(), blocking_.output_flags());
  // A shell may have reset the tty while we were stopped.
  reset_prog_mode();
  follow_terminal_size();  // refresh() would take LINES and COLUMNS as they were
  clearok(curscr, TRUE);
  refresh();
  curs_set(0);
  switch_input_modes(true);
  screen_.start();
}

void TerminalSession::repaint_next_update() {
  screen_.rewrite_all();
  clearok(curscr, TRUE);
}

void TerminalSession::frame_drawn() {
  if (recording_ == nullptr || first_frame_drawn_) {
    return;
  }
  first_frame_drawn_ = true;
  SignalHandlers::set_crash_unlink({});  // from here the new file is the recording
  recording_->commit();
  // Only now is the file the recording's own (before, it may be the old one, kept).
  if (tee_ && tee_->writer()) {
    SignalHandlers::set_crash_recording(recording_->fd(), tee_->writer()->start());
  }
}

void TerminalSession::record_resize() {
  // Once for each size: a resize comes as two KEY_RESIZE (our resizeterm's and curses' own).
  if (tee_ && size() != recorded_size_) {
    recorded_size_ = size();
    tee_->resized(recorded_size_);
  }
}

void TerminalSession::send_output() {
  if (tee_) {
    tee_->send();
  }
}

}  // namespace donut::view
