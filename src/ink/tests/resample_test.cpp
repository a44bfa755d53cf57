#include "ink/resample.h"

#include <gtest/gtest.h>

TEST(ResampleInTime, PointsAtTheRateWithTheEndsKept) {
  // 1 s along x at 10 mm/s, recorded unevenly.
  const ink::Stroke s = {{0, 0, 0}, {1, 0, 0.1}, {7, 0, 0.7}, {10, 0, 1.0}};
  const ink::Stroke r = ink::resample_in_time(s, 4);
  ASSERT_EQ(r.size(), 5u);  // 0, 0.25, 0.5, 0.75, 1.0 s
  EXPECT_DOUBLE_EQ(r[1].x, 2.5);
  EXPECT_DOUBLE_EQ(r[2].t, 0.5);
  EXPECT_DOUBLE_EQ(r.back().x, 10);
  EXPECT_DOUBLE_EQ(r.back().t, 1.0);
}

TEST(ResampleInTime, UntimedInkIsLeftAlone) {
  const ink::Stroke s = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(ink::resample_in_time(s, 40).size(), 3u);
  ink::Ink ink;
  ink.strokes = {s};
  EXPECT_FALSE(ink::has_time(ink));
  ink.strokes.push_back({{0, 0, 1}, {1, 1, 1.5}});
  EXPECT_TRUE(ink::has_time(ink));
}
