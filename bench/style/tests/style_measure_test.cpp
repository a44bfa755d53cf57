#include "style_measure.h"

#include <gtest/gtest.h>

#include <cmath>

namespace style_bench {
namespace {

// "ll l": upright strokes two x-heights tall, optionally sheared.
ink::Ink strokes(double lean_deg, double gap) {
  ink::Ink ink;
  ink.text = "ll l";
  const double t = std::tan(lean_deg * M_PI / 180), xh = 2.5;
  for (int i = 0; i < 3; ++i) {
    const double x = i * gap * xh + (i == 2 ? gap * xh : 0);
    ink.strokes.push_back({{x, 0, 0}, {x + t * 2 * xh, -2 * xh, 0}});
  }
  return ink;
}

TEST(StyleMeasure, RecoversSlantWidthAndLifts) {
  const Features upright = line_features(strokes(0, 1), 2.5);
  const Features leaning = line_features(strokes(15, 1), 2.5);
  EXPECT_NEAR(upright[0], 0, 1e-9);
  EXPECT_NEAR(leaning[0], 15, 1e-6);
  EXPECT_NEAR(upright[3], 1.0, 1e-9);  // one lift per letter
  EXPECT_NEAR(upright[4], 2.0, 1e-9);  // two x-heights drawn per letter
  const Features wide = line_features(strokes(0, 2), 2.5);
  EXPECT_NEAR(wide[1], 2 * upright[1], 1e-9);
}

TEST(StyleMeasure, DistanceIsInUnitsOfTheWritersSpread) {
  const Features a{0, 1, 2, 1, 3}, b{10, 1, 2, 1, 3}, spread{5, 1, 1, 1, 1};
  EXPECT_NEAR(style_distance(a, a, spread), 0, 1e-12);
  EXPECT_NEAR(style_distance(a, b, spread), std::sqrt(4.0 / 5), 1e-12);
  const Features s = writer_spread({a, b});
  EXPECT_NEAR(s[0], std::sqrt(50.0), 1e-9);
  EXPECT_EQ(s[1], 0);
}

}  // namespace
}  // namespace style_bench
