// SPDX-License-Identifier: MIT
#include "donut/view/interactive.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "donut/app/headless.hpp"
#include "donut/colour/palette.hpp"
#include "donut/files/output_file.hpp"
#include "donut/frame/frame_renderer.hpp"
#include "donut/frame/mode_drawing.hpp"
#include "donut/frame/snapshot.hpp"
#include "donut/input/keys.hpp"
#include "donut/scene/model.hpp"
#include "donut/scene/tour.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"
#include "donut/text/unicode_locale.hpp"
#include "donut/ui/controller.hpp"
#include "donut/ui/looks.hpp"
#include "donut/ui/status_line.hpp"
#include "donut/view/fault_injection.hpp"
#include "donut/view/recording.hpp"
#include "donut/view/screen.hpp"
#include "donut/view/signals.hpp"
#include "donut/view/terminal.hpp"

namespace donut::view {
namespace {

using Clock = TerminalSession::Clock;
static_assert(std::is_same_v<Clock, LoopClock>);

// After a stall (a suspend, a slow terminal) the donut moves on by at most this much.
constexpr double kLongestStepSeconds = 0.25;
// Below this a rate is the remainder of stepping it back to 0 (0.6 - 3 * 0.2 is -6e-17 rad/s),
// which would take over a century to move the picture by a cell: the donut stands still.
constexpr double kSlowestRate = 1e-12;

// What this terminal's locale can show. Without UTF-8 the ramps with non-ASCII glyphs leave the
// Tab cycle (the one asked for must be shown, or it is an error) and a mode that draws Unicode
// falls back to text, which the status line says.
struct Displayable {
  Options options;
  RampLibrary ramps;
  std::string_view mode_unavailable;  // the mode asked for, when it fell back
  bool ramps_left_out = false;        // ramps with non-ASCII glyphs are not in the Tab cycle
  std::string locale_note;            // and why, when the locale asked for is missing
};

Displayable displayable(const Options& options, const RampLibrary& ramps) {
  Displayable shown{options, ramps, {}, false, {}};
  const bool unicode = unicode_locale();
  // The mode asked for, or the first one along its fallback chain that this locale shows.
  const RenderMode mode = showable_mode(options.start.mode, unicode ? kAllGlyphs : 0);
  if (mode != options.start.mode) {
    shown.mode_unavailable = mode_spec(options.start.mode).name;
    shown.locale_note = missing_locale_note();
    shown.options.start.mode = mode;
  }
  if (unicode) {
    return shown;
  }
  const LuminanceRamp& asked = ramps[options.start.ramp];
  if (!asked.ascii_only()) {
    throw InputError(needs_unicode_message(unshowable_ramp(options.ramp_origin, asked.name()),
                                           "choose another ramp"));
  }
  std::vector<LuminanceRamp> ascii;
  for (const LuminanceRamp& ramp : ramps.ramps()) {
    if (ramp.ascii_only()) {
      ascii.push_back(ramp);
    }
  }
  shown.ramps_left_out = ascii.size() < ramps.size();
  shown.ramps = RampLibrary(std::move(ascii));
  shown.options.start.ramp = shown.ramps.find(asked.name());
  return shown;
}

// Colour where nothing asked for it or against it and the terminal has 256 colours or more.
Displayable coloured_by_default(const Displayable& shown, const TerminalColours& colours) {
  Displayable coloured = shown;
  const std::size_t palette = find_palette(kDefaultPalette);
  if (shown.options.colour_by_default && colours.depth() != ColourDepth::Eight &&
      colours.available(palette)) {
    coloured.options.start.palette = palette;
  }
  return coloured;
}

// The picture fills the part of the terminal drawn in, which drawn_size() already keeps within
// the largest frame --size allows (a terminal can claim any size, and so can LINES and COLUMNS
// where it reports none).
CellGrid cell_grid_for(TerminalSize size, double cell_aspect) {
  return {std::clamp(size.columns, 0, kMaxFrameSide), std::clamp(size.rows, 0, kMaxFrameSide),
          cell_aspect};
}

bool too_small(TerminalSize size) {
  return size.columns < kSmallestPicture.columns || size.rows < kSmallestPicture.rows;
}

class InteractiveLoop {
 public:
  InteractiveLoop(const Displayable& shown, LoadedMesh mesh, TerminalSession& terminal,
                  FrameLog& frame_log)
      : options_(shown.options),
        frame_log_(frame_log),
        ramps_(shown.ramps),
        mode_unavailable_(shown.mode_unavailable),
        locale_note_(shown.locale_note),
        terminal_(terminal),
        model_(options_.start, cell_grid_for(terminal.size(), options_.cell_aspect), options_.fps,
               std::move(mesh)),
        period_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(1.0 / options_.fps))),
        frame_rate_(period_),
        bindings_(options_.mouse, options_.screensaver) {
    // A screensaver shows the donut alone; nothing but quitting answers a key.
    view_.status_line = options_.status_line && !options_.screensaver;
    context_.ramp_count = ramps_.size();
    context_.unicode = unicode_locale();
    context_.ramps_left_out = shown.ramps_left_out;
    look_ = options_.look;
  }

  // Returns 0, or the errno of a read from the terminal that failed.
  int run() {
    const auto start = Clock::now();
    auto last = start;
    auto next_frame = last;
    bool paced = true;  // this frame is the one next_frame was for, not an answer to a key
    while (!quit_ && SignalHandlers::termination() == 0) {
      const auto now = Clock::now();
      if (options_.screensaver) {
        model_.set_rates(wandering_rates(options_.start.rates,
                                         std::chrono::duration<double>(now - start).count()));
      }
      const double elapsed =
          std::min(std::chrono::duration<double>(now - last).count(), kLongestStepSeconds);
      follow_tour(elapsed);
      model_.advance(elapsed);
      last = now;
      const bool moving = picture_moves();
      draw(paced, moving);

      std::optional<Clock::time_point> deadline;
      if (moving) {
        if (paced) {
          next_frame += period_;
        }
        if (next_frame < now) {  // fell behind, or only now moving: start afresh rather than rush
          next_frame = now + period_;
        }
        deadline = next_frame;
      } else {
        // One more frame, without the featured field or the notice.
        deadline = answers_.next_expiry();
      }
      paced = wait_for_frame_or_input(deadline);
    }
    return read_error_;
  }

 private:
  // Whether the picture changes as time goes by; when it does not, only input redraws it.
  bool picture_moves() const {
    const AngularRates& rates = model_.rates();
    // A screensaver's rates wander away from 0 even when they start there, and a tour moves on.
    const bool turning = options_.screensaver || tour_period_ > 0 ||
                         std::max({std::abs(rates.alpha), std::abs(rates.beta),
                                   std::abs(rates.gamma)}) >= kSlowestRate;
    // A change of shape runs to its end, paused or still (Model::pass_time).
    return (model_.changing_shape() || (turning && !model_.paused())) &&
           !too_small(terminal_.size());
  }

  // The tour (with -s, or --tour): the stop it is at, `seconds` later, unless paused. The stops
  // are chosen at the first frame, once the terminal's colours are known.
  void follow_tour(double seconds) {
    if (tour_period_ <= 0) {
      return;
    }
    if (tour_.empty()) {
      // Any palette but "off" tells whether this terminal shows colour at all.
      const bool colour = terminal_.screen().colours().available(kPaletteOff + 1);
      tour_looks_ = tour_looks(options_.start, ramps_);
      tour_ = tour_stops(options_.start, context_.unicode, colour,
                         {model_.shape_count(), options_.shape_pinned, tour_looks_});
    }
    if (!model_.paused()) {
      tour_seconds_ += seconds;
    }
    // The look switches at the transition's midpoint, where the shapes' own change starts.
    const std::size_t shown =
        tour_moment(tour_.size(), static_cast<double>(tour_period_), tour_seconds_).shown();
    if (shown != tour_shown_) {
      tour_shown_ = shown;
      apply_tour_stop(model_, tour_[shown]);
    }
  }

  void draw(bool paced, bool moving) {
    // Before anything that may return early: an expired featured field must not keep the
    // still loop waking (see run()).
    answers_.expire(Clock::now());
    const TerminalSize size = terminal_.size();
    if (repaint_) {
      terminal_.repaint_next_update();
      repaint_ = false;
    }
    Screen& screen = terminal_.screen();
    shown_ = {};
    if (too_small(size)) {
      screen.draw_too_small(size, answers_.notice(), answers_.notice_short());
      terminal_.frame_drawn();
      return;
    }
    const LuminanceRamp& ramp = ramps_[model_.state().ramp];
    const std::size_t palette = model_.state().palette;
    TerminalColours& colours = screen.colours();
    colours.use(palette, mode_drawing(model_.state().mode).two_colours);
    const CellFrame& frame = renderer_.render(model_, ramp, colours.shown(), colours.backgrounds());
    status_.clear();
    if (view_.status_line) {
      StatusExtras extras;
      extras.measured_fps = frame_rate_.measured();
      extras.still = !model_.paused() && !picture_moves();
      extras.featured = answers_.featured();
      extras.colour_unavailable = palette != kPaletteOff && !colours.shown();
      extras.colour_levels =
          colours.shown() && colours.fewer_levels() ? static_cast<int>(colours.levels()) : 0;
      if (colours.shown() && terminal_.direct_colour_missing() &&
          colours.depth() != ColourDepth::Direct) {
        extras.direct_colour_fallback = colours.depth() == ColourDepth::Indexed ? 256 : 8;
      }
      extras.help_shown = view_.help;
      extras.ramp_name_width = ramp_name_width_;
      extras.mode_unavailable = mode_unavailable_;
      extras.locale_note = locale_note_;
      extras.notice = answers_.notice();
      extras.notice_short = answers_.notice_short();
      if (look_ && wears_look(looks()[*look_], ramps_, model_.state())) {
        extras.look = looks()[*look_].name;
      }
      // One column short: the bottom-right cell stays unwritten (see screen.cpp).
      compose_status_line(model_, ramp.name(), frame.width() - 1, extras, status_);
    }
    terminal_.note_write_error(screen.draw(frame, status_, view_));
    terminal_.frame_drawn();
    shown_ = {&frame, colours.shown() ? palette : kPaletteOff,
              colours.depth() == ColourDepth::Direct ? ColourDepth::Direct : ColourDepth::Indexed};
    const auto drawn = Clock::now();
    if (paced || !moving) {  // a frame drawn early for a key would read as a faster rate
      frame_rate_.count(drawn, !moving);
    }
    frame_log_.record(drawn);
    if (!fault_checked_) {
      fault_checked_ = true;
      inject_fault_if_asked();
    }
  }

  // Handles keys and signals until the deadline (forever when empty). Returns true when the
  // deadline passed, false as soon as something to show arrived (a key, a resize, a resume),
  // so that every key is answered at once, whatever the frame rate.
  bool wait_for_frame_or_input(std::optional<Clock::time_point> deadline) {
    for (;;) {
      const bool changed = terminal_.wait(deadline) && handle_pending_input();
      if (changed || quit_ || SignalHandlers::termination() != 0) {
        return false;
      }
      if (deadline && Clock::now() >= *deadline) {
        return true;
      }
    }
  }

  void say(std::string text, std::string_view short_text = {}) {
    answers_.say(std::move(text), short_text, Clock::now());
  }

  // S: the picture of the state the keys before it left (drawn first, so that `Tab S` in one
  // burst saves the new ramp) into the working directory; the status line (or the too-small
  // screen) says where to, or why not.
  void save_snapshot_of_screen() {
    draw(false, picture_moves());
    if (shown_.frame == nullptr) {
      say("cannot save: the screen is too small for a picture", "not saved");
      return;
    }
    const CellFrame* frame = shown_.frame;
    // An 8-colour terminal shows the block modes without background colours (they cannot be
    // dimmed); the snapshot has them all the same, as --dump --colour writes it.
    if (shown_.palette != kPaletteOff && mode_drawing(model_.state().mode).two_colours &&
        !terminal_.screen().colours().backgrounds()) {
      frame = &renderer_.render(model_, ramps_[model_.state().ramp], true, true);
    }
    say(save_snapshot(*frame, model_.state().mode, shown_.palette, shown_.depth, ".",
                      std::time(nullptr))
            .notice);
  }

  // Does what an action's reaction asks for; the answer itself is drawn next.
  void react(const Reaction& reaction) {
    answers_.take(reaction, Clock::now());
    quit_ = quit_ || reaction.quit;
    repaint_ = repaint_ || reaction.repaint;
    if (reaction.snapshot) {
      save_snapshot_of_screen();
    }
    if (reaction.look_steps != 0) {
      // The status line names it until a setting changes.
      look_ = next_look(look_, reaction.look_steps, context_.unicode);
      DonutState dressed = model_.state();
      wear_look(looks()[*look_], ramps_, dressed);
      model_.wear(dressed);
    }
  }

  // Returns whether anything arrived that needs a redraw.
  bool handle_pending_input() {
    bool changed = false;
    if (SignalHandlers::take_suspend()) {
      terminal_.suspend();
      changed = true;
    }
    if (SignalHandlers::take_continued()) {
      terminal_.resume_after_stop();
      changed = true;
    }
    while (const auto event = terminal_.read_event()) {
      if (std::holds_alternative<Resize>(*event)) {
        terminal_.record_resize();
        model_.set_screen(cell_grid_for(terminal_.size(), options_.cell_aspect));
        repaint_ = true;
        changed = true;
      } else if (const auto command = bindings_.command_for(*event)) {
        ActionContext context = context_;
        context.drag = command->drag;
        react(apply(command->action, model_, view_, context));
        changed = true;
      }
    }
    if (terminal_.read_error() != 0) {
      // Nothing more can come (stdin not open for reading, say): end as on a hangup.
      read_error_ = terminal_.read_error();
      quit_ = true;
      changed = true;
    }
    return changed;
  }

  const Options& options_;
  FrameLog& frame_log_;
  const RampLibrary& ramps_;
  const int ramp_name_width_ = longest_ramp_name(ramps_);
  const std::string_view mode_unavailable_;
  const std::string locale_note_;
  TerminalSession& terminal_;
  Model model_;
  FrameRenderer renderer_;
  ViewState view_;
  Clock::duration period_;
  FrameRateMeter frame_rate_;
  StatusLine status_;  // reused every frame
  InputBindings bindings_;
  ActionContext context_;            // what every action is told (the drag aside)
  KeyAnswers answers_;               // the featured field and the notice, each for a while
  std::optional<std::size_t> look_;  // the look --look or the look key chose, worn or not
  // The tour: seconds a stop (0: none), its stops, the one shown and its time so far.
  const int tour_period_ = options_.tour.value_or(options_.screensaver ? kDefaultTourSeconds : 0);
  std::vector<TourLook> tour_looks_;  // what the looks' stops wear
  std::vector<TourStop> tour_;
  std::size_t tour_shown_ = 0;
  double tour_seconds_ = 0.0;
  bool quit_ = false;
  bool repaint_ = false;  // repaint the whole screen once
  struct {
    const CellFrame* frame = nullptr;   // the renderer's, as drawn; none while too small
    std::size_t palette = kPaletteOff;  // its colours, when the terminal showed them
    // A snapshot's colours: 24-bit when the terminal has them.
    ColourDepth depth = ColourDepth::Indexed;
  } shown_;  // the picture on the screen
  bool fault_checked_ = false;
  int read_error_ = 0;  // errno of a failed read from the terminal
};

// One line on stderr, after the terminal is restored, for what went wrong during the run.
void report(const std::string& problem) {
  std::fprintf(stderr, "donut-tui: %s\n", printable(problem).c_str());
}

}  // namespace

int run_interactive(const Options& options, const RampLibrary& ramps) {
  check_terminal_usable();
  const Displayable shown = displayable(options, ramps);
  LoadedMesh mesh = load_model(options);  // a bad file is said before the terminal changes
  FrameLog frame_log(options.frame_log, Clock::now());
  std::optional<OutputFile> recording;
  if (!options.record.empty()) {
    check_room_for_recording();
    // An existing file is replaced only once the run has drawn its first frame.
    recording.emplace(options.record, "--record", "the recording",
                      OutputFile::Existing::ReplacedAtCommit);
  }
  int signal = 0;
  int read_error = 0;
  int write_error = 0;
  {
    SignalHandlers signals;
    {
      TerminalSession terminal(signals, options.mouse, recording ? &*recording : nullptr);
      try {
        inject_start_fault_if_asked();
        const Displayable drawn = coloured_by_default(shown, terminal.screen().colours());
        InteractiveLoop loop(drawn, std::move(mesh), terminal, frame_log);
        read_error = loop.run();
        terminal.end();
        write_error = terminal.write_error();
      } catch (const std::bad_alloc&) {
        // The picture's buffers follow the terminal's size (up to drawn_size()): said as such,
        // not as main's "try a smaller --size", which the interactive run does not take.
        throw SystemError(terminal.out_of_memory("drawing the picture", terminal.size()));
      }
    }
    signal = SignalHandlers::termination();
  }
  int status = 0;
  if (read_error != 0) {
    report(std::string("cannot read the keyboard (standard input): ") + std::strerror(read_error));
    status = 1;
  }
  if (write_error != 0) {
    report(std::string("cannot write to the terminal (standard output): ") +
           std::strerror(write_error));
    status = 1;
  }
  if (const std::string problem = frame_log.close(); !problem.empty()) {
    report(problem);
    status = 1;
  }
  if (recording) {
    if (const std::string problem = recording->close("the recording was not all written");
        !problem.empty()) {
      report(problem);
      status = 1;
    }
  }
  if (signal != 0) {
    SignalHandlers::reraise(signal);
  }
  return status;
}

}  // namespace donut::view
