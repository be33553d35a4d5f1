// SPDX-License-Identifier: MIT
#include "donut/ui/status_line.hpp"

#include "donut/colour/palette.hpp"
#include "donut/scene/lighting.hpp"
#include "donut/scene/render_mode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <functional>

namespace donut {
namespace {

// The slots, in the order the line shows them; each is kept after the one before it (see Keep).
enum Slot : int {
  kSlotState,  // PAUSED, or the frame rate while it spins
  kSlotRates,
  kSlotRadius,
  kSlotMode,
  kSlotRamp,
  kSlotProjection,
  kSlotLight,
  kSlotDensity,
  kSlotColour,
  kSlotShadows,
  kSlotSamples,
  kSlotLook,    // the look worn: no slot at all without one, so that dropping it moves nothing
  kSlotSpeed,   // only where it is not 5, or a digit was just pressed: after the rest, so that
                // it moves nothing
  kSlotNotice,  // a message for a while (a snapshot saved): after the rest, so it moves nothing
  kSlotHelp,    // at the right end
  kSlotCount
};

// What stays when the line is short, most useful first: a slot shows only when every slot
// before it here does. Apart from the exceptions this is the order of the slots on the line.
enum Keep : int {
  kKeepPaused,
  kKeepNotice,    // the answer to a key that did something other than change a setting
  kKeepFeatured,  // what the user has just changed: the key's answer
  kKeepRates,
  kKeepSpeed,
  kKeepRadius,
  kKeepFrameRate,  // in the slot PAUSED takes, so that pausing moves nothing
  kKeepHelp,
  kKeepModeMissing,    // a mode asked for that the locale cannot show: say why
  kKeepColourMissing,  // colour asked for, but the terminal has none (or fewer levels, or no
                       // 24-bit colour where COLORTERM says it has): say why
  kKeepMode,
  kKeepRamp,
  kKeepProjection,
  kKeepColourBrief,  // the direct-colour note in fewer words, where the whole one would push
                     // out the fields before it here
  kKeepLight,
  kKeepDensity,
  kKeepColour,
  kKeepShadows,
  kKeepLook,
  kKeepSamples,
  kKeepCount
};

struct Field {
  int keep = 0;
  int width = 0;  // the slot: at least the text's length
  std::array<char, 96> text{};
  int length = 0;
};

__attribute__((format(printf, 4, 5))) void format(Field& field, int keep, int slot_width,
                                                  const char* pattern, ...) {
  field.keep = keep;
  std::va_list values;
  va_start(values, pattern);
  const int written = std::vsnprintf(field.text.data(), field.text.size(), pattern, values);
  va_end(values);
  field.length = std::clamp(written, 0, static_cast<int>(field.text.size()) - 1);
  field.width = std::max(slot_width, field.length);
}

void blank(Field& field, int keep, int slot_width) {
  format(field, keep, slot_width, "%s", "");
}

// Rounded as printed, without a minus sign on zero (0.6 - 3 * 0.2 is -1e-16).
double as_printed(double value) {
  return std::round(value * 100.0) / 100.0 + 0.0;
}

// A rate in five columns: -9.80 to 9.80, or +max / -max at the limit.
struct RateText {
  std::array<char, 16> text{};
};
RateText rate_text(double rate) {
  RateText out;
  if (rate >= kMaxRate || rate <= -kMaxRate) {
    std::snprintf(out.text.data(), out.text.size(), "%5s", rate > 0 ? "+max" : "-max");
  } else {
    // Five columns: -9.996 would round to -10.00, so the nearest to -10 keep one decimal.
    std::snprintf(out.text.data(), out.text.size(), rate <= -9.995 ? "%5.1f" : "%5.2f",
                  as_printed(rate));
  }
  return out;
}

// The longest of the rows' names (a member, or a member function), and at least `least`.
template <typename Rows, typename Name>
int longest_name(const Rows& rows, Name name, std::size_t least = 0) {
  std::size_t longest = least;
  for (const auto& row : rows) {
    longest = std::max(longest, std::string_view(std::invoke(name, row)).size());
  }
  return static_cast<int>(longest);
}

int digits(int value) {
  int count = 1;
  for (; value >= 10; value /= 10) {
    ++count;
  }
  return count;
}

int longest_light_name() {
  return longest_name(light_presets(), &LightPreset::name, std::strlen("custom"));
}

int longest_mode_name() {
  return longest_name(render_modes(), &ModeSpec::name);
}

int longest_palette_name() {
  return longest_name(colour_palettes(), &ColourPalette::name);
}

// The slot widths for the usual values: "x -9.80 y -9.80 z -9.80", "R 9.75" (10 reads max; the
// other shapes' slot is as wide as the longest of their fields, see shape_width),
// "density 0.96 max", "samples 1052x352" (up to nine digits and the x).
constexpr int kRatesWidth = 23;
constexpr int kRadiusWidth = 6;
constexpr int kDensityWidth = 16;
constexpr int kSamplesWidth = 17;
constexpr int kShadowsWidth = 7;  // "shadows"; "shadows off" as the answer to the key
constexpr int kGap = 2;           // columns between slots

// The field a key just changed is kept first; it keeps its place on the line.
void keep_featured_first(StatusField featured, std::array<Field, kSlotCount>& fields) {
  constexpr auto slot_of =
      std::to_array<std::pair<StatusField, Slot>>({{StatusField::Radius, kSlotRadius},
                                                   {StatusField::Shape, kSlotRadius},
                                                   {StatusField::Mode, kSlotMode},
                                                   {StatusField::Density, kSlotDensity},
                                                   {StatusField::Projection, kSlotProjection},
                                                   {StatusField::Light, kSlotLight},
                                                   {StatusField::Ramp, kSlotRamp},
                                                   {StatusField::Colour, kSlotColour},
                                                   {StatusField::Shadows, kSlotShadows},
                                                   {StatusField::Speed, kSlotSpeed}});
  for (const auto& [field, slot] : slot_of) {
    if (field == featured) {
      fields[static_cast<std::size_t>(slot)].keep = kKeepFeatured;
    }
  }
}

// The slot of a shape other than the torus: as wide as the longest such field ("superquadric e1
// 0.30"), so that stepping through them moves no other field (the torus's "R 2.00" keeps its
// own, narrower slot, so that the line at the start stays as it was). A model's name is cut to
// it.
int shape_width() {
  static const int width = [] {
    std::size_t longest = 0;
    for (const SurfaceSpec& spec : surface_table()) {
      if (spec.kind == SurfaceKind::Torus) {
        continue;
      }
      std::size_t length = spec.name.size();
      if (spec.parameter_count > 0) {
        const SurfaceParameter& main = spec.parameters[0];
        std::array<char, 32> value{};  // its widest: the high end, " e1 2.00"
        length += 2 + main.label.size() +
                  static_cast<std::size_t>(
                      std::max(0, std::snprintf(value.data(), value.size(), "%4.2f", main.high)));
      }
      longest = std::max(longest, length);
    }
    return static_cast<int>(longest);
  }();
  return width;
}

// A shape other than the torus, where the torus shows R: its name and its main parameter
// ("superquadric e1 0.30", "sphere"), from the surface table; a model's name ("gem.obj").
void compose_shape_field(const Model& model, std::array<Field, kSlotCount>& fields) {
  const SurfaceSpec& spec = model.surface();
  const int width = shape_width();
  if (spec.parameter_count == 0) {
    const auto length = static_cast<int>(spec.name.size());
    if (length > width) {  // "a-very-long-na..."
      format(fields[kSlotRadius], kKeepRadius, width, "%.*s...", width - 3, spec.name.data());
    } else {
      format(fields[kSlotRadius], kKeepRadius, width, "%.*s", length, spec.name.data());
    }
    return;
  }
  const SurfaceParameter& main = spec.parameters[0];
  format(fields[kSlotRadius], kKeepRadius, width, "%.*s %.*s %4.2f",
         static_cast<int>(spec.name.size()), spec.name.data(), static_cast<int>(main.label.size()),
         main.label.data(), model.surface_values()[0]);
}

// How much the mode's field says of a mode asked for that the locale cannot show: why and the
// locale missing, why, or the mode alone.
enum ModeWords { kModeAlone, kModeNeeds, kModeWhy };

void mode_field(Field& field, RenderMode shown, const StatusExtras& extras, ModeWords words) {
  const std::string_view mode = mode_spec(shown).name;
  if (extras.mode_unavailable.empty() || words == kModeAlone) {
    format(field, kKeepMode, longest_mode_name(), "%.*s", static_cast<int>(mode.size()),
           mode.data());
    return;
  }
  const bool note = words == kModeWhy && !extras.locale_note.empty();
  format(field, kKeepModeMissing, longest_mode_name(), "%.*s (%.*s needs UTF-8%s%.*s)",
         static_cast<int>(mode.size()), mode.data(),
         static_cast<int>(extras.mode_unavailable.size()), extras.mode_unavailable.data(),
         note ? "; " : "", note ? static_cast<int>(extras.locale_note.size()) : 0,
         extras.locale_note.data());
}

// The frame rate's field: "PAUSED", "still", "30 fps" or "29/30 fps".
void compose_state_field(const Model& model, const StatusExtras& extras,
                         std::array<Field, kSlotCount>& fields) {
  const DonutState& state = model.state();
  const double measured_fps = extras.measured_fps;
  const bool lagging = measured_fps > 0.0 && measured_fps < 0.9 * model.fps();
  // "PAUSED" or "30 fps", or "29/30 fps" (measured / target) when it cannot keep up: that one
  // pushes the fields after it along while it lasts, as something is wrong. With every rate at
  // 0 nothing is drawn until a key: "still", not a frame rate.
  const int state_width = std::max(6, digits(model.fps()) + 4);
  if (state.paused) {
    format(fields[kSlotState], kKeepPaused, state_width, "%s", "PAUSED");
  } else if (extras.still) {
    format(fields[kSlotState], kKeepFrameRate, state_width, "%s", "still");
  } else if (lagging) {
    format(fields[kSlotState], kKeepFrameRate, state_width, "%.0f/%d fps", measured_fps,
           model.fps());
  } else {
    format(fields[kSlotState], kKeepFrameRate, state_width, "%d fps", model.fps());
  }
}

// The colour shown in 256 (or 8) colours for want of a direct-colour terminfo entry: why, or
// in fewer words (`brief`) the number of colours alone.
void direct_colour_note(Field& field, const DonutState& state, const StatusExtras& extras,
                        bool brief) {
  const std::string_view colour = colour_palettes()[state.palette].name;
  format(field, brief ? kKeepColourBrief : kKeepColourMissing, 7 + longest_palette_name(),
         brief ? "colour %.*s (%d)" : "colour %.*s (%d: no direct-colour terminfo)",
         static_cast<int>(colour.size()), colour.data(), extras.direct_colour_fallback);
}

// The colour's field, and why it is not what was asked for where it is not.
void compose_colour_field(const DonutState& state, const StatusExtras& extras,
                          std::array<Field, kSlotCount>& fields) {
  const std::string_view colour = colour_palettes()[state.palette].name;
  const int colour_width = 7 + longest_palette_name();
  if (state.palette == kPaletteOff && extras.featured != StatusField::Colour) {
    blank(fields[kSlotColour], kKeepColour, colour_width);
  } else if (extras.colour_unavailable) {
    format(fields[kSlotColour], kKeepColourMissing, colour_width, "colour %.*s (no colours here)",
           static_cast<int>(colour.size()), colour.data());
  } else if (extras.direct_colour_fallback > 0) {
    direct_colour_note(fields[kSlotColour], state, extras, false);
  } else if (extras.colour_levels > 0) {
    format(fields[kSlotColour], kKeepColourMissing, colour_width, "colour %.*s (%d levels)",
           static_cast<int>(colour.size()), colour.data(), extras.colour_levels);
  } else {
    format(fields[kSlotColour], kKeepColour, colour_width, "colour %.*s",
           static_cast<int>(colour.size()), colour.data());
  }
}

void compose_fields(const Model& model, std::string_view ramp_name, const StatusExtras& extras,
                    std::array<Field, kSlotCount>& fields) {
  const DonutState& state = model.state();
  const SampleCounts counts = model.sample_counts();
  const std::string_view light = state.light < 0
                                     ? std::string_view("custom")
                                     : light_presets()[static_cast<std::size_t>(state.light)].name;

  compose_state_field(model, extras, fields);
  format(fields[kSlotRates], kKeepRates, kRatesWidth, "x %s y %s z %s",
         rate_text(state.rates.alpha).text.data(), rate_text(state.rates.beta).text.data(),
         rate_text(state.rates.gamma).text.data());
  if (state.speed == kDefaultSpeed && extras.featured != StatusField::Speed) {
    blank(fields[kSlotSpeed], kKeepSpeed, 0);  // as the rates say: no room taken
  } else {
    format(fields[kSlotSpeed], kKeepSpeed, 0, "speed %d", state.speed);
  }
  if (model.surface().kind != SurfaceKind::Torus) {
    compose_shape_field(model, fields);
  } else if (state.major_radius <= kMinMajorRadius || state.major_radius >= kMaxMajorRadius) {
    format(fields[kSlotRadius], kKeepRadius, kRadiusWidth, "R %4s",
           state.major_radius <= kMinMajorRadius ? "min" : "max");
  } else {
    format(fields[kSlotRadius], kKeepRadius, kRadiusWidth, "R %4.2f", state.major_radius);
  }
  mode_field(fields[kSlotMode], state.mode, extras, kModeWhy);
  format(fields[kSlotRamp], kKeepRamp, 5 + extras.ramp_name_width, "ramp %.*s",
         static_cast<int>(ramp_name.size()), ramp_name.data());
  const std::string_view projection =
      kProjectionNames.at(static_cast<std::size_t>(state.projection)).short_name;
  format(fields[kSlotProjection], kKeepProjection, 5, "%.*s", static_cast<int>(projection.size()),
         projection.data());
  format(fields[kSlotLight], kKeepLight, 6 + longest_light_name(), "light %.*s",
         static_cast<int>(light.size()), light.data());
  if (model.density() == 1.0 && extras.featured != StatusField::Density) {
    blank(fields[kSlotDensity], kKeepDensity, kDensityWidth);  // 1, and nobody just asked
  } else {
    // Two decimals, three below 0.1 so that every step shows.
    format(fields[kSlotDensity], kKeepDensity, kDensityWidth,
           model.density() < 0.1 ? "density %.3f%s" : "density %.2f%s", model.density(),
           model.density_at_limit() ? " max" : "");
  }
  compose_colour_field(state, extras, fields);
  // "shadows" while they are on; "shadows off" only as the answer to the key.
  if (model.shadows()) {
    format(fields[kSlotShadows], kKeepShadows, kShadowsWidth, "%s", "shadows");
  } else if (extras.featured == StatusField::Shadows) {
    format(fields[kSlotShadows], kKeepShadows, kShadowsWidth, "%s", "shadows off");
  } else {
    blank(fields[kSlotShadows], kKeepShadows, kShadowsWidth);
  }
  if (model.surface().kind == SurfaceKind::Mesh) {
    blank(fields[kSlotSamples], kKeepSamples, kSamplesWidth);  // triangles, not samples
  } else {
    format(fields[kSlotSamples], kKeepSamples, kSamplesWidth, "samples %dx%d", counts.theta,
           counts.phi);
  }
  format(fields[kSlotLook], kKeepLook, 0, extras.look.empty() ? "%.*s" : "look %.*s",
         static_cast<int>(extras.look.size()), extras.look.data());
  format(fields[kSlotNotice], kKeepNotice, 0, "%.*s", static_cast<int>(extras.notice.size()),
         extras.notice.data());
  if (extras.help_shown) {
    blank(fields[kSlotHelp], kKeepHelp, 6);
  } else {
    format(fields[kSlotHelp], kKeepHelp, 6, "%s", "? help");
  }
  keep_featured_first(extras.featured, fields);
}

// Whether `these` keep a slot that `those` leave out.
bool keeps_more(const std::array<bool, kSlotCount>& these,
                const std::array<bool, kSlotCount>& those) {
  for (std::size_t slot = 0; slot < these.size(); ++slot) {
    if (these[slot] && !those[slot]) {
      return true;
    }
  }
  return false;
}

// Which slots the line keeps: in Keep's order until one does not fit; a notice or a featured
// field too long for the line is left out rather than taking the rest with it.
std::array<bool, kSlotCount> kept_slots(const std::array<Field, kSlotCount>& fields, int width) {
  std::array<bool, kSlotCount> kept{};
  int used = -kGap;
  for (int keep = 0; keep < kKeepCount; ++keep) {
    const auto field = std::find_if(fields.begin(), fields.end(),
                                    [keep](const Field& f) { return f.keep == keep; });
    if (field == fields.end() || (field->length == 0 && field->width == 0)) {
      continue;
    }
    int cost = field->width + kGap;
    if (used + cost > width && (keep == kKeepFeatured || keep == kKeepNotice)) {
      continue;
    }
    if (used + cost > width && keep == kKeepPaused) {
      cost = field->length + kGap;  // alone on a very short line, without its slot's padding
    }
    if (used + cost > width) {
      break;
    }
    kept[static_cast<std::size_t>(field - fields.begin())] = true;
    used += cost;
  }
  return kept;
}

}  // namespace

void compose_status_line(const Model& model, std::string_view ramp_name, int width,
                         const StatusExtras& extras, StatusLine& line) {
  std::array<Field, kSlotCount> fields;
  compose_fields(model, ramp_name, extras, fields);
  std::array<bool, kSlotCount> kept = kept_slots(fields, width);
  if (!kept[kSlotNotice] && !extras.notice.empty() && !extras.notice_short.empty()) {
    format(fields[kSlotNotice], kKeepNotice, 0, "%.*s",
           static_cast<int>(extras.notice_short.size()), extras.notice_short.data());
    kept = kept_slots(fields, width);
  }
  // Why the mode fell back in fewer words, or not at all, where the whole note does not fit: it
  // would take every field after it off the line.
  for (const ModeWords words : {kModeNeeds, kModeAlone}) {
    if (!kept[kSlotMode] && !extras.mode_unavailable.empty()) {
      mode_field(fields[kSlotMode], model.state().mode, extras, words);
      kept = kept_slots(fields, width);
    }
  }
  // The direct-colour note in fewer words where the whole one leaves out what they keep.
  if (extras.direct_colour_fallback > 0 && fields[kSlotColour].keep == kKeepColourMissing) {
    const Field whole = fields[kSlotColour];
    direct_colour_note(fields[kSlotColour], model.state(), extras, true);
    const std::array<bool, kSlotCount> brief = kept_slots(fields, width);
    if (keeps_more(brief, kept)) {
      kept = brief;
    } else {
      fields[kSlotColour] = whole;
    }
  }
  line.clear();
  line.text.reserve(static_cast<std::size_t>(std::max(width, 0)));  // once: no line is longer
  const auto pad_to = [&line](int column) {
    if (static_cast<int>(line.text.size()) < column) {
      line.text.append(static_cast<std::size_t>(column) - line.text.size(), ' ');
    }
  };
  int column = 0;
  bool first = true;
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const Field& field = fields[static_cast<std::size_t>(slot)];
    if (!kept[static_cast<std::size_t>(slot)]) {
      continue;
    }
    if (!first) {
      column += kGap;
    }
    first = false;
    if (slot == kSlotHelp) {
      column = std::max(column, width - field.width);  // the hint sits at the right end
    }
    if (field.length > 0) {
      pad_to(column);
      line.text.append(field.text.data(), static_cast<std::size_t>(field.length));
    }
    column += field.width;
  }
  line.emphasised = kept[kSlotState] && model.paused() ? fields[kSlotState].length : 0;
}

std::string status_line(const Model& model, std::string_view ramp_name, int width,
                        const StatusExtras& extras) {
  StatusLine line;
  compose_status_line(model, ramp_name, width, extras, line);
  return line.text;
}

int longest_ramp_name(const RampLibrary& ramps) {
  return longest_name(ramps.ramps(), &LuminanceRamp::name);
}

}  // namespace donut
