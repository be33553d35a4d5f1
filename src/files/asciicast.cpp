// SPDX-License-Identifier: MIT
#include "donut/files/asciicast.hpp"

#include <algorithm>
#include <array>

#include <nlohmann/json.hpp>

#include "donut/text/utf8.hpp"

namespace donut {
namespace {

using Json = nlohmann::ordered_json;

// One line of the recording: compact, UTF-8 kept as it is, anything undecodable as U+FFFD.
std::string line_of(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// How many bytes at the end of `bytes` begin a character that is not complete yet (0 to 3).
std::size_t unfinished_tail(std::string_view bytes) {
  for (std::size_t back = 1; back <= 3 && back <= bytes.size(); ++back) {
    const auto byte = static_cast<unsigned char>(bytes[bytes.size() - back]);
    if (utf8_continuation(byte)) {
      continue;  // a continuation byte: the lead is further back
    }
    const std::size_t length = std::max<std::size_t>(1, utf8_length(byte));  // a stray byte: 1
    return length > back ? back : 0;
  }
  return 0;
}

// The private modes left out of a recording (see without_input_modes).
constexpr std::array<std::string_view, 11> kInputModes = {
    "9", "1000", "1001", "1002", "1003", "1004", "1005", "1006", "1015", "1016", "2004"};
// A mode switch longer than this is no sequence this program sends: passed on as it is.
constexpr std::size_t kLongestModeSwitch = 64;

bool is_input_mode(std::string_view number) {
  return std::find(kInputModes.begin(), kInputModes.end(), number) != kInputModes.end();
}

// The DECSET or DECRST sequence `parameters` + `final` keeps once the input modes are out of
// it: empty when it switched only those.
std::string kept_switch(std::string_view parameters, char final) {
  if (parameters.empty()) {
    return std::string("\033[?") + final;  // no mode named: not one of ours either
  }
  std::string kept;
  while (!parameters.empty()) {
    const std::size_t end = std::min(parameters.find(';'), parameters.size());
    const std::string_view number = parameters.substr(0, end);
    if (!is_input_mode(number)) {
      kept.append(kept.empty() ? "" : ";").append(number);
    }
    parameters.remove_prefix(std::min(end + 1, parameters.size()));
  }
  return kept.empty() ? std::string() : "\033[?" + kept + final;
}

}  // namespace

std::string without_input_modes(std::string_view bytes, std::string& carried) {
  std::string text = std::move(carried);
  carried.clear();
  text.append(bytes);
  constexpr std::string_view kStart = "\033[?";
  std::string kept;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t escape = text.find('\033', at);
    kept.append(text, at, escape == std::string::npos ? std::string::npos : escape - at);
    if (escape == std::string::npos) {
      break;
    }
    const std::string_view rest = std::string_view(text).substr(escape);
    if (rest.size() < kStart.size() && kStart.starts_with(rest)) {
      carried.assign(rest);  // perhaps a switch's start
      break;
    }
    if (!rest.starts_with(kStart)) {
      kept.push_back('\033');
      at = escape + 1;
      continue;
    }
    const std::size_t end = rest.find_first_not_of("0123456789;", kStart.size());
    if (end == std::string_view::npos && rest.size() < kLongestModeSwitch) {
      carried.assign(rest);  // the rest of the switch is still to come
      break;
    }
    const char final = end == std::string_view::npos ? '\0' : rest[end];
    if (final == 'h' || final == 'l') {
      kept += kept_switch(rest.substr(kStart.size(), end - kStart.size()), final);
      at = escape + end + 1;
    } else {
      kept.append(kStart);  // another sequence: as it is
      at = escape + kStart.size();
    }
  }
  return kept;
}

std::size_t format_event_time(std::int64_t nanoseconds,
                              std::span<char, kEventTimeSize> out) noexcept {
  const std::int64_t microseconds = std::max<std::int64_t>(0, (nanoseconds + 500) / 1000);
  std::array<char, kEventTimeSize> reversed{};
  std::size_t digits = 0;
  for (std::int64_t left = microseconds; digits < 7 || left > 0; left /= 10) {
    if (digits == 6) {
      reversed[digits++] = '.';
    }
    reversed[digits++] = static_cast<char>('0' + left % 10);
  }
  for (std::size_t at = 0; at < digits; ++at) {
    out[at] = reversed[digits - 1 - at];
  }
  return digits;
}

AsciicastWriter::AsciicastWriter(OutputFile& file, const AsciicastHeader& header,
                                 Clock::time_point start)
    : file_(file), start_(start) {
  const Json line = {{"version", 2},
                     {"width", header.width},
                     {"height", header.height},
                     {"timestamp", header.timestamp},
                     {"env", {{"TERM", header.term}}}};
  file_.write(line_of(line));
  file_.flush();
}

void AsciicastWriter::output(Clock::time_point at, std::string_view bytes) {
  std::string text = std::move(carried_);
  text.append(without_input_modes(bytes, carried_sequence_));
  const std::size_t tail = unfinished_tail(text);
  carried_.assign(text, text.size() - tail, tail);
  text.resize(text.size() - tail);
  if (!text.empty()) {
    event(at, "o", text);
  }
}

void AsciicastWriter::resize(Clock::time_point at, int width, int height) {
  event(at, "r", std::to_string(width) + "x" + std::to_string(height));
}

void AsciicastWriter::finish(Clock::time_point at, std::string_view restore) {
  if (!file_.out_of_room()) {
    return;
  }
  std::string unfinished;  // none: the restore bytes end no sequence half-way
  file_.write_last(event_line(at, "o", without_input_modes(restore, unfinished)));
}

std::string AsciicastWriter::output_event_tail(std::string_view bytes) {
  return event_tail("o", bytes);
}

std::string AsciicastWriter::event_tail(std::string_view code, std::string_view data) {
  const std::string line = line_of(Json::array({0, code, data}));
  return line.substr(line.find(','));
}

std::string AsciicastWriter::event_line(Clock::time_point at, std::string_view code,
                                        const std::string& data) const {
  // The time as the crash handler writes it (to the microsecond, as asciinema writes them).
  std::array<char, kEventTimeSize> time{};
  const std::size_t length = format_event_time(
      std::chrono::duration_cast<std::chrono::nanoseconds>(at - start_).count(), time);
  std::string line = "[";
  line.append(time.data(), length);
  line += event_tail(code, data);
  return line;
}

void AsciicastWriter::event(Clock::time_point at, std::string_view code, const std::string& data) {
  file_.write(event_line(at, code, data));
  file_.flush();
}

}  // namespace donut
