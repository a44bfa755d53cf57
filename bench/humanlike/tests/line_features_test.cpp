#include "line_features.h"

#include <gtest/gtest.h>

#include <cmath>

namespace humanlike {
namespace {

constexpr double kXh = 2.5;

// A straight stroke from a to b with `n` points, t advancing 1/rate a point.
ink::Stroke segment(double ax, double ay, double bx, double by, int n) {
  ink::Stroke s;
  for (int i = 0; i < n; ++i) {
    const double f = double(i) / (n - 1);
    s.push_back({ax + f * (bx - ax), ay + f * (by - ay), 0});
  }
  return s;
}

// A "V": down two x-heights and up again, `n` points a side; the inside angle is about 28 degrees.
ink::Stroke vee(double x, int n) {
  ink::Stroke s = segment(x, -2 * kXh, x + 0.25 * kXh, 0, n);
  const ink::Stroke up = segment(x + 0.25 * kXh, 0, x + 0.5 * kXh, -2 * kXh, n);
  s.insert(s.end(), up.begin() + 1, up.end());
  return s;
}

ink::Stroke circle(double radius, int n) {
  ink::Stroke s;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * i / n;
    s.push_back({radius * std::sin(a), -radius + radius * std::cos(a), 0});
  }
  return s;
}

TEST(Features, KnownSlantAndLifts) {
  ink::Ink ink;
  ink.text = "lll";
  const double lean = std::tan(20 * M_PI / 180);
  for (int i = 0; i < 3; ++i)
    ink.strokes.push_back(segment(i * kXh, 0, i * kXh + lean * 2 * kXh, -2 * kXh, 5));
  const Features f = line_features(ink, kXh);
  EXPECT_NEAR(f[0], 20, 1e-6);   // slant, degrees
  EXPECT_NEAR(f[3], 1.0, 1e-9);  // three lifts, three letters
  ink.strokes.push_back(segment(10, 0, 10, -kXh, 3));
  EXPECT_NEAR(line_features(ink, kXh)[3], 4.0 / 3, 1e-9);
}

TEST(Features, ASharpTurnCountsOnceWhateverThePointDensity) {
  for (int n : {3, 10, 200}) {
    ink::Ink ink;
    ink.text = "v";
    ink.strokes.push_back(vee(0, n));
    const Features f = line_features(ink, kXh);
    const double path_xh = 2 * std::hypot(0.25, 2.0);
    EXPECT_NEAR(f[kSharpTurns], 1 / path_xh, 0.02) << n << " points a side";
  }
}

TEST(Features, ACircleTurnsSmoothlyOnePerRadius) {
  for (int n : {24, 400}) {
    ink::Ink ink;
    ink.text = "o";
    ink.strokes.push_back(circle(kXh, n));  // radius one x-height
    const Features f = line_features(ink, kXh);
    EXPECT_EQ(f[kSharpTurns], 0) << n;
    EXPECT_NEAR(f[kCurvature], 1.0, 0.05) << n;  // radians per x-height of path
  }
}

TEST(Features, StraightStrokesDoNotTurn) {
  ink::Ink ink;
  ink.text = "ll";
  ink.strokes = {segment(0, 0, 0, -2 * kXh, 50), segment(kXh, 0, kXh, -kXh, 2)};
  const Features f = line_features(ink, kXh);
  EXPECT_NEAR(f[kCurvature], 0, 1e-9);
  EXPECT_EQ(f[kSharpTurns], 0);
  EXPECT_NEAR(f[kStrokeLength], 1.5, 1e-9);  // the median of 2 and 1 x-heights
}

TEST(Features, SpeedFromTimeStampsAndNoneWithout) {
  ink::Ink ink;
  ink.text = "l";
  ink.strokes.push_back(segment(0, 0, 0, -2 * kXh, 41));  // 40 steps of 0.05 x-heights
  EXPECT_TRUE(std::isnan(line_features(ink, kXh)[kSpeed]));
  stamp_times(ink, 40);  // one second of pen-down time
  EXPECT_NEAR(line_features(ink, kXh)[kSpeed], 2.0, 1e-9);
}

TEST(Features, ResampleKeepsTheSpacing) {
  const ink::Stroke r = resample(segment(0, 0, 1, 0, 7), 0.25);
  ASSERT_EQ(r.size(), 5u);
  for (size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(r[i].x, 0.25 * double(i), 1e-12);
  EXPECT_EQ(resample(segment(0, 0, 0.1, 0, 2), 0.25).size(), 1u);
}

}  // namespace
}  // namespace humanlike
