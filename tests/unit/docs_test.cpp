// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>

#include "donut/input/keys.hpp"
#include "donut/options/option_details.hpp"
#include "donut/options/option_table.hpp"
#include "donut/scene/render_mode.hpp"

namespace donut {
namespace {

// The man page the build wrote (donut-tui-docs), its roff escapes taken out.
std::string man_page_text() {
  std::ifstream file(std::string(DONUT_BUILD_DIR) + "/doc/donut-tui.1");
  std::stringstream raw;
  raw << file.rdbuf();
  std::string text = raw.str();
  std::string plain;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      plain += text[i];
      continue;
    }
    const char next = text[++i];
    if (next == 'f' && i + 1 < text.size()) {
      ++i;  // \fB, \fI, \fR
    } else if (next == '-') {
      plain += '-';
    } else if (next == 'e') {
      plain += '\\';
    } else if (next != '&') {
      plain += '\\';
      plain += next;
    }
  }
  return plain;
}

TEST(ManPage, ListsEveryOptionWithItsValuesAndDefault) {
  const std::string page = man_page_text();
  ASSERT_NE(page.find(".TH DONUT-TUI 1"), std::string::npos) << "no man page in the build";
  for (const OptionRow& row : option_table()) {
    for (const std::string& spelling : row.spellings()) {
      EXPECT_TRUE(page.find(".TP\n" + spelling) != std::string::npos ||
                  page.find(", " + spelling) != std::string::npos)
          << spelling;
    }
    const std::string what = row.details.empty() ? row.summary : row.details;
    const auto entry = page.find("\n" + what + ".");
    ASSERT_NE(entry, std::string::npos) << row.long_name() << ": " << what;
    const std::string body = page.substr(entry + 1, page.find('\n', entry + 1) - entry - 1);
    if (!row.range().empty()) {
      EXPECT_NE(body.find(" Values: " + row.range() + "."), std::string::npos) << body;
    }
    if (!row.default_value.empty()) {
      EXPECT_NE(body.find(" Default: " + row.default_value + "."), std::string::npos) << body;
    } else if (!row.unset.empty()) {
      EXPECT_NE(body.find(" Without it: " + row.unset + "."), std::string::npos) << body;
    }
    if (row.config_key) {
      EXPECT_NE(body.find(" Config key: " + row.key() + "."), std::string::npos) << body;
    }
  }
}

// The man page's sentences stand in a table of their own, by long name: each is its option's,
// once, and says more than the summary (which the man page shows where there is none).
TEST(ManPage, EachSentenceOfTheDetailsTableIsItsOptions) {
  std::set<std::string_view> seen;
  for (const OptionDetails& entry : option_details()) {
    EXPECT_TRUE(seen.insert(entry.name).second) << entry.name << " twice";
    const OptionRow* row = find_option(entry.name);
    ASSERT_NE(row, nullptr) << entry.name << " is no option";
    EXPECT_EQ(row->long_name(), entry.name) << "not by its long name";
    EXPECT_EQ(row->details, entry.text) << entry.name;
    EXPECT_NE(row->summary, entry.text) << entry.name << ": the summary says it already";
  }
}

TEST(ManPage, ListsEveryRowOfTheKeyTableAndEveryMode) {
  const std::string page = man_page_text();
  for (const KeyCommand& command : key_table()) {
    EXPECT_NE(page.find(".TP\n" + std::string(command.keys) + "\n" +
                        std::string(command.description) + "\n"),
              std::string::npos)
        << command.keys;
  }
  for (const ModeSpec& mode : render_modes()) {
    EXPECT_NE(page.find(".TP\n" + std::string(mode.name) + "\n"), std::string::npos) << mode.name;
  }
}

// Whoever opens the template with man -l is told it is one, and where the page is; the page the
// build wrote has neither that note nor a placeholder left.
TEST(ManPage, TheTemplateSaysWhereThePageIs) {
  std::ifstream file(std::string(DONUT_SOURCE_DIR) + "/doc/donut-tui.1.in");
  std::stringstream raw;
  raw << file.rdbuf();
  const std::string source = raw.str();
  const auto note = source.find(".SH \"THIS IS THE TEMPLATE\"");
  ASSERT_NE(note, std::string::npos);
  EXPECT_LT(note, source.find(".SH NAME"));
  EXPECT_NE(source.find("man \\-l build/doc/donut\\-tui.1"), std::string::npos);
  const std::string page = man_page_text();
  EXPECT_EQ(page.find("TEMPLATE"), std::string::npos);
  for (const char* placeholder :
       {"@OPTIONS@", "@KEYS@", "@MODES@", "@CONFIG_KEYS@", "@EXAMPLE_CONFIG@", "@VERSION@",
        "@DATADIR@", "@BUILT_DATADIR@"}) {
    EXPECT_EQ(page.find(placeholder), std::string::npos) << placeholder;
  }
}

}  // namespace
}  // namespace donut
