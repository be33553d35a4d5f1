// SPDX-License-Identifier: MIT
#include "donut/view/screen.hpp"

#include <curses.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cwchar>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "donut/colour/palette.hpp"
#include "donut/files/unique_fd.hpp"
#include "donut/files/write_all.hpp"
#include "donut/frame/composers.hpp"
#include "donut/frame/screen_plan.hpp"
#include "donut/input/keys.hpp"
#include "donut/view/terminfo.hpp"

namespace donut::view {
namespace {

// How many cells of `length` can be written from (row, column) without touching the bottom-right
// cell: writing there makes curses wrap past the end of the screen, which corrupts its buffers
// on a one-column screen.
int writable(int row, int column, int length) {
  if (row == LINES - 1) {
    length = std::min(length, COLS - 1 - column);
  }
  return std::max(0, length);
}

void put_text(int row, int column, const char* text, int length) {
  const int cells = writable(row, column, length);
  if (cells > 0) {
    mvaddnstr(row, column, text, cells);
  }
}

void put_centered(int row, const std::string& text, int columns) {
  const int length = std::min(static_cast<int>(text.size()), columns);
  put_text(row, std::max(0, (columns - length) / 2), text.c_str(), length);
}

// The attribute that makes PAUSED stand out: reverse video, else bold, where the terminal has it.
chtype emphasis() {
  const chtype supported = term_attrs();
  for (const chtype attribute : {A_REVERSE, A_BOLD, A_STANDOUT}) {
    if ((supported & attribute) != 0) {
      return attribute;
    }
  }
  return A_NORMAL;
}

void put_status_line(int row, const StatusLine& status) {
  const int length = static_cast<int>(status.text.size());
  const int emphasised = std::clamp(status.emphasised, 0, length);
  if (emphasised > 0) {
    attron(emphasis());
    put_text(row, 0, status.text.c_str(), emphasised);
    attroff(emphasis());
  }
  put_text(row, emphasised, status.text.c_str() + emphasised, length - emphasised);
}

// The memory file a frame is written into before it goes out whole (see Screen::update), or
// none: where memfd_create fails, or where a file size limit (ulimit -f) is set, which a large
// frame could reach (SIGXFSZ).
UniqueFd frame_capture() {
  if (rlimit limit{}; ::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur != RLIM_INFINITY) {
    return UniqueFd();
  }
  return UniqueFd(::memfd_create("donut-tui frame", MFD_CLOEXEC));
}

}  // namespace

struct Screen::Scratch {
  std::vector<cchar_t> row;       // cells of a row of the picture, handed to curses at once
  std::vector<chtype> ascii_row;  // the same for ASCII glyphs
  std::vector<HelpLine> help;     // the help page shown
  CellFrame settled;              // the frame as written (see settle_frame)
  UniqueFd capture;               // where curses writes a frame (see update), or none
  std::string bytes;              // a frame's bytes, on their way out
};

Screen::Screen() : scratch_(std::make_unique<Scratch>()) {}

void Screen::start() {
  colours_.start();
  if (!scratch_->capture.valid()) {
    scratch_->capture = frame_capture();
  }
  synchronized_ = answered_synchronized_ || !terminfo_string("Sync").empty();
  rewrite_all();
}

void Screen::take_synchronized_updates(bool taken) {
  answered_synchronized_ = taken;
  synchronized_ = taken || !terminfo_string("Sync").empty();
}

Screen::~Screen() = default;

// Writes cells [first, end) of one row of the picture: each cell's glyph, and the colour pair
// and attributes of its shades. ASCII glyphs with a pair a chtype holds go in as chtypes, which
// curses copies as they are; the others through cchar_t, which curses measures cell by cell.
void Screen::put_cells(const CellFrame& frame, int row, int first, int end) {
  const Cell* source = frame.row(row);
  std::vector<chtype>& narrow = scratch_->ascii_row;
  narrow.resize(static_cast<std::size_t>(frame.width()));
  int narrow_end = first;
  for (; narrow_end < end; ++narrow_end) {
    const Cell& cell = source[narrow_end];
    const TerminalColours::Style style = colours_.style_of(cell, narrow_end, row);
    if (cell.glyph >= 0x80 || style.pair > 0xFF) {
      break;
    }
    narrow[static_cast<std::size_t>(narrow_end - first)] =
        cell.glyph | static_cast<chtype>(style.attributes) | COLOR_PAIR(style.pair);
  }
  if (narrow_end == end) {
    mvaddchnstr(row, first, narrow.data(), end - first);
    return;
  }
  std::vector<cchar_t>& cells = scratch_->row;
  cells.resize(static_cast<std::size_t>(frame.width()));
  const bool can_reverse = (term_attrs() & A_REVERSE) != 0;
  for (int x = first; x < end; ++x) {
    const Cell& cell = source[x];
    // A kReversed cell (monochrome blocks): the other pixels' glyph in reverse video.
    const bool reversed = cell.background == kReversed && can_reverse;
    const wchar_t glyph[2] = {
        static_cast<wchar_t>(reversed ? reversed_block(cell.glyph) : cell.glyph), L'\0'};
    const TerminalColours::Style style = colours_.style_of(cell, x, row);
    int pair = style.pair;
    setcchar(&cells[static_cast<std::size_t>(x - first)], glyph,
             static_cast<attr_t>(style.attributes | (reversed ? A_REVERSE : 0)),
             static_cast<short>(std::min(pair, 0x7FFF)), &pair);
  }
  mvadd_wchnstr(row, first, cells.data(), end - first);
}

// The help box over the picture: page `page` of the key table, its bottom border saying which
// page and what the help key does (see help_box in keys.hpp).
void Screen::draw_help_box(int columns, int rows, int page) {
  const HelpBox box = help_box(columns, rows);
  if (box.height == 0) {
    return;
  }
  const int pages = help_page_count(columns, rows);
  page = std::clamp(page, 0, pages - 1);
  std::vector<HelpLine>& lines = scratch_->help;
  help_page(columns, rows, page, lines);
  const int left = box.left;
  const int top = box.top;
  const int right = left + box.width - 1;
  const int bottom = top + box.height - 1;
  for (int row = top; row <= bottom; ++row) {
    mvhline(row, left, ' ', box.width);
  }
  mvhline(top, left + 1, ACS_HLINE, box.width - 2);
  mvhline(bottom, left + 1, ACS_HLINE, box.width - 2);
  mvvline(top + 1, left, ACS_VLINE, box.height - 2);
  mvvline(top + 1, right, ACS_VLINE, box.height - 2);
  mvaddch(top, left, ACS_ULCORNER);
  mvaddch(top, right, ACS_URCORNER);
  mvaddch(bottom, left, ACS_LLCORNER);
  mvaddch(bottom, right, ACS_LRCORNER);
  const std::string_view title = help_title();
  attron(A_BOLD);
  mvaddnstr(top, left + 2, title.data(), std::min(static_cast<int>(title.size()), box.width - 4));
  attroff(A_BOLD);
  const HelpFooter footer = help_footer(page, pages, box.width - 4);
  if (footer.length > 0) {
    mvaddnstr(bottom, right - 1 - footer.length, footer.text.data(), footer.length);
  }
  const int text_left = left + 2;
  for (std::size_t i = 0; i < lines.size() && static_cast<int>(i) < box.text_rows; ++i) {
    const HelpLine& line = lines[i];
    const int row = top + 1 + static_cast<int>(i);
    if (!line.keys.empty()) {
      mvaddnstr(row, text_left, line.keys.data(), static_cast<int>(line.keys.size()));
    }
    if (!line.text.empty()) {
      mvaddnstr(row, text_left + line.text_column, line.text.data(),
                static_cast<int>(line.text.size()));
    }
  }
}

int Screen::draw(const CellFrame& frame, const StatusLine& status_line, const ViewState& view) {
  // Only the cells that differ from the last frame go to curses (about a quarter of them while
  // it spins, none while it is paused; see span_to_write), unless something else that decides
  // the picture's look changed: then every row is written whole.
  const bool same = shown_.valid && shown_.frame.width() == frame.width() &&
                    shown_.frame.height() == frame.height() &&
                    shown_.colours == colours_.generation() && shown_.help == view.help &&
                    shown_.help_page == view.help_page && shown_.columns == COLS &&
                    shown_.rows == LINES;
  // A frame smaller than the screen (a screen larger than the largest frame) leaves a border.
  if (!same && (frame.width() != COLS || frame.height() != LINES)) {
    erase();
  }
  // What is written: the frame as it may show without a difference the eye sees (settle_frame),
  // which is then what the screen shows.
  CellFrame& settled = scratch_->settled;
  settled = frame;  // the same size as before in steady state: no allocation
  settle_frame(settled, same ? &shown_.frame : nullptr, colours_.plan());
  for (int row = 0; row < settled.height(); ++row) {
    const Span span = span_to_write(settled, same ? &shown_.frame : nullptr, row);
    if (span.first < span.end) {
      put_cells(settled, row, span.first, span.end);
    }
  }
  // On the terminal's bottom row, which is the frame's unless the terminal is taller than the
  // largest frame: then nothing else writes that row, and it is cleared for a shorter line.
  if (LINES - 1 >= frame.height()) {
    move(LINES - 1, 0);
    clrtoeol();
  }
  if (!status_line.text.empty() && frame.height() > 0) {
    put_status_line(LINES - 1, status_line);
  }
  if (view.help) {
    draw_help_box(frame.width(), frame.height(), view.help_page);
  }
  wnoutrefresh(stdscr);
  const int error = update();
  std::swap(shown_.frame, settled);
  shown_.colours = colours_.generation();
  shown_.help = view.help;
  shown_.help_page = view.help_page;
  shown_.columns = COLS;
  shown_.rows = LINES;
  shown_.valid = true;
  return error;
}

// curses writes an update in pieces of its output buffer, sized for the screen curses started
// on (about 2 KB at 80x24), each a write() of its own: a frame in colour took several, and a
// terminal may show the first before the rest comes, a torn frame. So its update goes into a
// memory file meanwhile (standard output's place for that long; curses writes to that
// descriptor), and then out in one write(), between the markers of a synchronized update where
// the terminal takes them. Where there is no memory file (or the file size limit could stop
// one), curses writes as it does, and the markers around it. Returns 0 or the errno that
// stopped a write.
int Screen::update() {
  std::string& bytes = scratch_->bytes;
  bytes.clear();
  if (synchronized_) {
    bytes += "\x1b[?2026h";
  }
  const UniqueFd output(scratch_->capture.valid() ? ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3)
                                                  : -1);
  const int capture = scratch_->capture.get();
  if (!output.valid() || ::dup2(capture, STDOUT_FILENO) < 0) {
    // Straight to standard output around curses' update, whose buffer is empty before it and
    // flushed at its end (as the session's mode switches are written).
    int error = bytes.empty() ? 0 : write_all(STDOUT_FILENO, bytes);
    doupdate();
    if (synchronized_) {
      const int end_error = write_all(STDOUT_FILENO, "\x1b[?2026l");
      error = error != 0 ? error : end_error;
    }
    return error;
  }
  doupdate();
  const off_t length = ::lseek(capture, 0, SEEK_CUR);
  ::dup2(output.get(), STDOUT_FILENO);
  const std::size_t start = bytes.size();
  bytes.resize(start + static_cast<std::size_t>(std::max<off_t>(length, 0)));
  const ssize_t got = ::pread(capture, bytes.data() + start, bytes.size() - start, 0);
  bytes.resize(start + static_cast<std::size_t>(std::max<ssize_t>(got, 0)));
  ::lseek(capture, 0, SEEK_SET);
  if (synchronized_) {
    bytes += "\x1b[?2026l";
  }
  // As with curses' own writes, only the markers' failure is told (a terminal gone away is a
  // hangup, seen as such).
  const int error = write_all(STDOUT_FILENO, bytes);
  return synchronized_ ? error : 0;
}

void Screen::draw_too_small(TerminalSize size, std::string_view notice,
                            std::string_view short_notice) {
  rewrite_all();
  erase();
  const int middle = std::max(0, size.rows / 2 - 1);
  put_centered(middle, "too small", size.columns);
  if (size.rows > 1) {
    put_centered(middle + 1, "q quits", size.columns);
  }
  if (!notice.empty()) {
    // On the bottom row, over "q quits" (or "too small") when there is no other.
    const bool whole = static_cast<int>(notice.size()) <= size.columns || short_notice.empty();
    const std::string_view said = whole ? notice : short_notice;
    const int row = std::max(0, size.rows - 1);
    move(row, 0);
    clrtoeol();
    put_centered(row, std::string(said), size.columns);
  }
  wnoutrefresh(stdscr);
  doupdate();
}

}  // namespace donut::view
