#include <gtest/gtest.h>

#include "donut/angles.hpp"

TEST(Angles, Wrap) { EXPECT_DOUBLE_EQ(donut::wrap_angle(-1.0), donut::kTwoPi - 1.0); }
