// SPDX-License-Identifier: MIT
#include "donut/asciicast.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "donut/utf8.hpp"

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

}  // namespace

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
  text.append(bytes);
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

void AsciicastWriter::event(Clock::time_point at, std::string_view code, const std::string& data) {
  // To the microsecond, as asciinema writes them.
  const double seconds = std::round(std::chrono::duration<double>(at - start_).count() * 1e6) / 1e6;
  file_.write(line_of(Json::array({seconds, code, data})));
  file_.flush();
}

}  // namespace donut
