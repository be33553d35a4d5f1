// SPDX-License-Identifier: MIT
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <clocale>
#include <csignal>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "donut/app/headless.hpp"
#include "donut/files/write_all.hpp"
#include "donut/options/options.hpp"
#include "donut/ramps/ramp_search.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/text/unicode_locale.hpp"
#include "donut/view/interactive.hpp"
#include "donut/view/signals.hpp"

namespace {

// Whether everything written to standard output got there; says so on stderr when not.
bool output_written() {
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "donut-tui: could not write to standard output (disk full or closed pipe?)\n";
    return false;
  }
  return true;
}

// --benchmark: its progress line on a terminal, wiped when a signal ends the run, which then ends
// by that signal as it would have without the line.
void benchmark(const donut::Options& options, const donut::RampLibrary& ramps) {
  donut::BenchmarkProgress progress;
  progress.out = isatty(STDERR_FILENO) == 1 ? &std::cerr : nullptr;  // a script gets the figures
  progress.columns = [] {
    winsize size{};
    return ::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 ? static_cast<int>(size.ws_col) : 0;
  };
  std::optional<donut::view::TerminationWatch> watch;
  if (progress.out != nullptr) {
    watch.emplace();
    progress.interrupted_by = donut::view::TerminationWatch::arrived();
  }
  donut::run_benchmark(options, ramps, std::cout, progress);
  const bool watched = watch.has_value();
  watch.reset();  // the defaults back: from here a signal ends the program itself
  if (const int signal = *donut::view::TerminationWatch::arrived(); watched && signal != 0) {
    donut::view::SignalHandlers::reraise(signal);  // also when it came after the last frame
  }
}

// A closed standard input, output or error would be the next file opened (a recording, say),
// which would then be read as keys or be written over: /dev/null stands in. Standard output's
// stand-in is opened for reading, so writing to it still fails and is reported.
void stand_in_for_closed_standard_files() {
  for (const auto& [fd, flags] :
       {std::pair{STDIN_FILENO, O_RDONLY}, std::pair{STDOUT_FILENO, O_RDONLY},
        std::pair{STDERR_FILENO, O_WRONLY}}) {
    if (::fcntl(fd, F_GETFD) == -1) {
      const int null = ::open("/dev/null", flags);
      if (null != fd && null >= 0) {
        ::dup2(null, fd);
        ::close(null);
      }
    }
  }
}

// Another program may have left standard output or error non-blocking (O_NONBLOCK belongs to the
// open file, shared with the shell and whatever else has it): stdio would then give up at the
// first full pipe or terminal, a frame or a message cut short. They are blocking while donut-tui
// writes, and get their flags back at the end; the interactive run hands them back first, since
// its terminal session keeps them itself (and its crash handler restores them).
class BlockingOutputs {
 public:
  BlockingOutputs() {
    for (std::size_t stream = 0; stream < kStreams.size(); ++stream) {
      if (const int flags = donut::clear_nonblocking(kStreams[stream]);
          flags >= 0 && (flags & O_NONBLOCK) != 0) {
        flags_[stream] = flags;
      }
    }
  }
  BlockingOutputs(const BlockingOutputs&) = delete;
  BlockingOutputs& operator=(const BlockingOutputs&) = delete;
  ~BlockingOutputs() { put_back(); }

  void put_back() {
    std::cout.flush();
    std::cerr.flush();
    for (std::size_t stream = 0; stream < kStreams.size(); ++stream) {
      if (flags_[stream] >= 0) {
        ::fcntl(kStreams[stream], F_SETFL, flags_[stream]);
        flags_[stream] = -1;
      }
    }
  }

 private:
  static constexpr std::array<int, 2> kStreams = {STDOUT_FILENO, STDERR_FILENO};
  std::array<int, 2> flags_ = {-1, -1};  // as they were, where this made them blocking
};

int run(const std::vector<std::string>& args, BlockingOutputs& blocking) {
  auto parsed = donut::parse_command_line(args, donut::OptionEnvironment::of_this_process());
  if (const auto* early = std::get_if<donut::EarlyExit>(&parsed)) {
    std::cout << early->out;
    std::cerr << early->err;
    if (!early->out.empty() && !output_written()) {
      return 1;
    }
    return early->code;
  }
  auto& options = std::get<donut::Options>(parsed);
  const auto found =
      donut::find_ramps(options.ramp, donut::current_executable(args.at(0)), options.ramp_origin);
  options.start.ramp = found.asked;
  const donut::RampLibrary& ramps = found.library;
  donut::refuse_overwriting_ramps(ramps, "--record", options.record);
  donut::refuse_overwriting_ramps(ramps, "--frame-log", options.frame_log);
  switch (options.run) {
    case donut::kRunPrintConfig:
      std::cout << options.printed_config.value_or("");  // once the ramp it names is found
      break;
    case donut::kRunListRamps:
      std::cout << donut::ramp_listing(found, donut::unicode_locale());
      break;
    case donut::kRunDump: donut::run_dump(options, ramps, std::cout); break;
    case donut::kRunBenchmark: benchmark(options, ramps); break;
    default: blocking.put_back(); return donut::view::run_interactive(options, ramps);
  }
  return output_written() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // Characters (LC_CTYPE) are the user's, for curses and the ramps; nothing else is taken from
  // the locale (loading the other categories was a tenth of the start-up): numbers go out as they
  // are read, with a dot, whatever LC_NUMERIC says, since scripts parse them, and messages are in
  // English throughout.
  std::setlocale(LC_CTYPE, "");
  // A closed pipe or a file size limit makes a write fail, which is reported, instead of killing
  // the program with the terminal still in full-screen mode.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  stand_in_for_closed_standard_files();
  BlockingOutputs blocking;  // until the last message is out
  try {
    return run(std::vector<std::string>(argv, argv + argc), blocking);
  } catch (const donut::InputError& error) {
    std::cerr << "donut-tui: " << donut::printable(error.what()) << '\n';
    return donut::kExitUsage;
  } catch (const donut::SystemError& error) {
    std::cerr << "donut-tui: " << donut::printable(error.what()) << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "donut-tui: out of memory; try a smaller --size or --samples (or see ulimit -v)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "donut-tui: internal error: " << donut::printable(error.what()) << '\n';
    return 1;
  }
}
