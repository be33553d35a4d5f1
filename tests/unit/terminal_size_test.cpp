// SPDX-License-Identifier: MIT
#include "donut/options/terminal_size.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace donut {
namespace {

std::int64_t cells(TerminalSize size) {
  return std::int64_t{size.columns} * size.rows;
}

TEST(DrawnSize, TheWholeTerminalUpToTheCap) {
  EXPECT_EQ(drawn_size({80, 24}), (TerminalSize{80, 24}));
  EXPECT_EQ(drawn_size({1000, 250}), (TerminalSize{1000, 250}));
  EXPECT_EQ(drawn_size({1000, 1}), (TerminalSize{1000, 1}));
  EXPECT_EQ(drawn_size({1, 1000}), (TerminalSize{1, 1000}));
  EXPECT_EQ(drawn_size({0, 0}), (TerminalSize{0, 0}));  // unknown stays unknown
  EXPECT_EQ(drawn_size({0, 3000}), (TerminalSize{0, kMaxFrameSide}));
}

TEST(DrawnSize, NoSideLongerThanTheLargestFrame) {
  EXPECT_EQ(drawn_size({30000, 100}), (TerminalSize{kMaxFrameSide, 100}));
  EXPECT_EQ(drawn_size({100, 30000}), (TerminalSize{100, kMaxFrameSide}));
}

TEST(DrawnSize, ALargerTerminalShrunkToTheCellsAllowedKeepingItsShape) {
  EXPECT_EQ(drawn_size({3000, 3000}), (TerminalSize{500, 500}));
  EXPECT_EQ(drawn_size({30000, 30000}), (TerminalSize{500, 500}));
  EXPECT_EQ(drawn_size({65535, 65535}), (TerminalSize{500, 500}));
  const TerminalSize wide = drawn_size({1000, 400});
  EXPECT_LE(cells(wide), kMaxScreenCells);
  EXPECT_GE(cells(wide), kMaxScreenCells - 1000);  // no more lost than rounding takes
  EXPECT_NEAR(static_cast<double>(wide.columns) / wide.rows, 2.5, 0.02);
}

TEST(DrawnSize, NeverMoreCellsThanAllowed) {
  for (int columns = 1; columns <= 1200; columns += 37) {
    for (int rows = 1; rows <= 1200; rows += 41) {
      const TerminalSize drawn = drawn_size({columns, rows});
      EXPECT_LE(cells(drawn), kMaxScreenCells) << columns << "x" << rows;
      EXPECT_LE(drawn.columns, std::min(columns, kMaxFrameSide));
      EXPECT_LE(drawn.rows, std::min(rows, kMaxFrameSide));
      EXPECT_GE(drawn.columns, 1);
      EXPECT_GE(drawn.rows, 1);
    }
  }
}

TEST(SizeText, ColumnsByRows) {
  EXPECT_EQ(size_text({3000, 200}), "3000x200");
}

}  // namespace
}  // namespace donut
