// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

// What libFuzzer calls, defined by each target (declared, as -Wmissing-prototypes asks).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

// A property a fuzz target checks: on failure, say which and abort, so libFuzzer keeps the input.
#define DONUT_FUZZ_CHECK(condition)                                                         \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      std::fprintf(stderr, "%s:%d: property failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                         \
    }                                                                                       \
  } while (false)

namespace donut::fuzz {

// One line of printable text (UTF-8 and tabs allowed): what every user-facing message must be.
inline bool is_one_clean_line(std::string_view text) {
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20U && c != '\t') || byte == 0x7FU) {
      return false;
    }
  }
  return !text.empty();
}

}  // namespace donut::fuzz
