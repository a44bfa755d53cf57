#include "bench/stroke_match.h"

#include <gtest/gtest.h>

namespace {

ink::Stroke line(double x0, double y0, double x1, double y1) {
  ink::Stroke s;
  for (int i = 0; i <= 10; ++i) s.push_back({x0 + (x1 - x0) * i / 10, y0 + (y1 - y0) * i / 10, 0});
  return s;
}

ink::Ink page(std::initializer_list<ink::Stroke> strokes) {
  ink::Ink p;
  p.strokes = strokes;
  return p;
}

TEST(StrokeMatch, SameStrokesWithinTheToleranceMatch) {
  const ink::Stroke a = line(0, 0, 10, 0), b = line(20, 0, 20, 10), c = line(30, 0, 35, 5);
  ink::Stroke a2 = line(0, 0.02, 10, 0.02);
  a2.insert(a2.begin() + 3, {3.3, 0.01, 0});  // more points on the same path change nothing
  EXPECT_TRUE(bench::match_strokes(page({a, b, c}), page({a2, b, c}), 0.05).same());
  EXPECT_FALSE(
      bench::match_strokes(page({a, b, c}), page({line(0, 0.2, 10, 0.2), b, c}), 0.05).same());
}

TEST(StrokeMatch, CountsLostDoubledAndExtraStrokes) {
  const ink::Stroke a = line(0, 0, 10, 0), b = line(20, 0, 20, 10), c = line(30, 0, 35, 5),
                    stray = line(50, 50, 60, 60);
  bench::StrokeMatch m = bench::match_strokes(page({a, b, c}), page({a, c}), 0.05);
  EXPECT_EQ(m.lost, 1u);
  EXPECT_EQ(m.matched, 2u);
  m = bench::match_strokes(page({a, b, c}), page({a, b, b, c}), 0.05);
  EXPECT_EQ(m.doubled, 1u);
  EXPECT_EQ(m.lost, 0u);
  m = bench::match_strokes(page({a, b, c}), page({a, stray, b, c}), 0.05);
  EXPECT_EQ(m.extra, 1u);
  EXPECT_FALSE(m.same());
  m = bench::match_strokes(page({a, b, c}), page({a, b}), 0.05);
  EXPECT_EQ(m.lost, 1u);
  // Half a stroke is not the stroke.
  m = bench::match_strokes(page({a}), page({line(0, 0, 5, 0)}), 0.05);
  EXPECT_FALSE(m.same());
}

}  // namespace
