#include "style_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "style_measure.h"

namespace style_bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "ll l": strokes two x-heights tall, `gap` x-heights apart, t at 40 points per second.
ink::Ink strokes(double gap, bool timed) {
  ink::Ink ink;
  ink.text = "ll l";
  const double xh = 2.5;
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const double x = i * gap * xh + (i == 2 ? gap * xh : 0);
    ink::Stroke s;
    for (int j = 0; j <= 10; ++j) s.push_back({x, -0.2 * j * xh, timed ? double(n++) / 40 : 0.0});
    ink.strokes.push_back(s);
  }
  return ink;
}

TEST(StyleFeatures, TheUnionStartsWithTodaysFive) {
  const Union u = mean_union({strokes(1, true)}, 2.5);
  const Features five = line_features(strokes(1, true), 2.5);
  for (size_t k = 0; k < kTodaysFeatures; ++k) EXPECT_DOUBLE_EQ(u[k], five[k]) << k;
  EXPECT_NEAR(u[humanlike::kStrokeLength], 2.0, 1e-9);
  EXPECT_TRUE(std::isfinite(u[humanlike::kSpeed]));
}

TEST(StyleFeatures, MeansLeaveNaNOut) {
  // Speed is NaN without time stamps: the timed line's alone counts.
  const Union timed = mean_union({strokes(1, true)}, 2.5);
  const Union both = mean_union({strokes(1, true), strokes(1, false)}, 2.5);
  EXPECT_DOUBLE_EQ(both[humanlike::kSpeed], timed[humanlike::kSpeed]);
  EXPECT_TRUE(std::isnan(mean_union({strokes(1, false)}, 2.5)[humanlike::kSpeed]));
}

TEST(StyleFeatures, SpreadAndMedianPerFeature) {
  Union a{}, b{}, c{};
  a[0] = 1, b[0] = 3, c[0] = 5;
  a[1] = 2, b[1] = kNaN, c[1] = 4;
  const Union sd = union_spread({a, b, c});
  EXPECT_DOUBLE_EQ(sd[0], 2.0);
  EXPECT_DOUBLE_EQ(sd[1], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(sd[2], 0.0);
  const Union med = union_median({a, b, c});
  EXPECT_DOUBLE_EQ(med[0], 3.0);
  EXPECT_DOUBLE_EQ(med[1], 3.0);
}

TEST(StyleFeatures, DistanceInUnitsOfTheSpreadOverTheFeaturesItHas) {
  Union a{}, b{}, spread{};
  spread.fill(1);
  a[0] = 2;       // 2 spreads apart
  b[5] = 2;       // 2 spreads apart, among the humanlike features
  spread[6] = 0;  // no spread: left out
  a[7] = kNaN;    // NaN on one side: left out
  EXPECT_NEAR(union_distance(a, b, spread), std::sqrt(8.0 / 7.0), 1e-12);
  // Today's five only: the humanlike difference does not count.
  EXPECT_NEAR(union_distance(a, b, spread, kTodaysFeatures), std::sqrt(4.0 / 5.0), 1e-12);
  EXPECT_DOUBLE_EQ(union_distance(a, a, spread), 0.0);
  Union none{};
  EXPECT_DOUBLE_EQ(union_distance(a, b, none), 0.0);
}

}  // namespace
}  // namespace style_bench
