#include "svg/svg_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "svg/curve_builder.h"

namespace {

std::vector<ink::Stroke> strokes(const std::string& d, double tolerance = 0.02) {
  svg::CurveBuilder b(tolerance, 1'000'000);
  svg::parse_path_data(d, b);
  return b.take_strokes();
}

void expect_point(const ink::Point& p, double x, double y, double eps = 1e-9) {
  EXPECT_NEAR(p.x, x, eps);
  EXPECT_NEAR(p.y, y, eps);
}

TEST(PathData, LinesAbsoluteAndRelative) {
  auto s = strokes("M10 10 L20 10 l0 10 H5 h-5 V0 v3 z");
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].size(), 8u);
  expect_point(s[0][1], 20, 10);
  expect_point(s[0][2], 20, 20);
  expect_point(s[0][3], 5, 20);
  expect_point(s[0][4], 0, 20);
  expect_point(s[0][5], 0, 0);
  expect_point(s[0][6], 0, 3);
  expect_point(s[0][7], 10, 10);  // Z closes to the start
}

TEST(PathData, ImplicitLinetosAfterMovetoAndCompactNumbers) {
  auto s = strokes("m1,1 2,0 0,2M-1.5.5-2e1-3");
  ASSERT_EQ(s.size(), 2u);
  expect_point(s[0][1], 3, 1);
  expect_point(s[0][2], 3, 3);
  expect_point(s[1][0], -1.5, 0.5);
  expect_point(s[1][1], -20, -3);
}

TEST(PathData, SubpathsAfterCloseStartFromTheStart) {
  auto s = strokes("M5 5 l10 0 z l0 10");
  ASSERT_EQ(s.size(), 2u);
  expect_point(s[1][0], 5, 5);
  expect_point(s[1][1], 5, 15);
}

TEST(PathData, CubicAndSmoothCubic) {
  auto s = strokes("M0 0 C0 10 10 10 10 0 S20 -10 20 0");
  ASSERT_EQ(s.size(), 1u);
  // The first curve peaks at t = 0.5: (5, 7.5); S reflects (10,10) to (10,-10): the second is the
  // first mirrored, through (15, -7.5).
  double max_y = -1e9, min_y = 1e9;
  for (const ink::Point& p : s[0]) max_y = std::max(max_y, p.y), min_y = std::min(min_y, p.y);
  EXPECT_NEAR(max_y, 7.5, 0.02);
  EXPECT_NEAR(min_y, -7.5, 0.02);
  expect_point(s[0].back(), 20, 0);
  // The same with relative commands.
  auto r = strokes("m0 0 c0 10 10 10 10 0 s10 -10 10 0");
  ASSERT_EQ(r[0].size(), s[0].size());
  for (size_t i = 0; i < r[0].size(); ++i) expect_point(r[0][i], s[0][i].x, s[0][i].y);
}

TEST(PathData, QuadraticAndSmoothQuadratic) {
  auto s = strokes("M0 0 Q5 10 10 0 T20 0");
  double max_y = -1e9, min_y = 1e9;
  for (const ink::Point& p : s.at(0)) max_y = std::max(max_y, p.y), min_y = std::min(min_y, p.y);
  EXPECT_NEAR(max_y, 5, 0.02);   // the quadratic peaks at half its control height
  EXPECT_NEAR(min_y, -5, 0.02);  // T reflects the control point
  expect_point(s[0].back(), 20, 0);
  // S after a Q (and T after a C) uses the current point as its control: a straight quadratic.
  auto t = strokes("M0 0 C0 5 5 5 5 0 T10 0");
  for (const ink::Point& p : t.at(0)) {
    if (p.x > 5) {
      EXPECT_NEAR(p.y, 0, 1e-9);
    }
  }
}

TEST(PathData, ArcsHitTheirCircle) {
  // A half circle of radius 5 from (0,0) to (10,0). Sweep 1 is the positive-angle direction, which
  // in y-down coordinates runs clockwise on the screen: from the left end over the top, via (5,-5).
  auto s = strokes("M0 0 A5 5 0 0 1 10 0");
  for (const ink::Point& p : s.at(0)) EXPECT_NEAR(std::hypot(p.x - 5, p.y), 5, 1e-9);
  double min_y = 0;
  for (const ink::Point& p : s[0]) min_y = std::min(min_y, p.y);
  EXPECT_NEAR(min_y, -5, 0.02);
  expect_point(s[0].back(), 10, 0);
  // Sweep 0 goes the other way.
  auto o = strokes("M0 0 a5 5 0 0 0 10 0");
  double max_y = 0;
  for (const ink::Point& p : o.at(0)) max_y = std::max(max_y, p.y);
  EXPECT_NEAR(max_y, 5, 0.02);
}

TEST(PathData, LargeArcFlagAndRotatedEllipse) {
  // Radius 10, chord 10: the small arc is 60 degrees, the large one 300.
  auto small = strokes("M0 0 A10 10 0 0 1 10 0");
  auto large = strokes("M0 0 A10 10 0 1 1 10 0");
  EXPECT_LT(small.at(0).size() * 3, large.at(0).size());
  // An ellipse rx 10, ry 5 rotated 90 degrees: from (0,0) to (0,20) it is a half ellipse whose
  // widest point is 5 from the chord.
  auto rot = strokes("M0 0 A10 5 90 0 1 0 20");
  double widest = 0;
  for (const ink::Point& p : rot.at(0)) widest = std::max(widest, std::abs(p.x));
  EXPECT_NEAR(widest, 5, 0.02);
  // Radii too small are scaled up until the arc fits (here to a half circle of radius 5).
  auto scaled = strokes("M0 0 A1 1 0 0 1 10 0");
  for (const ink::Point& p : scaled.at(0)) EXPECT_NEAR(std::hypot(p.x - 5, p.y), 5, 1e-9);
  // Zero radius: a straight line.
  auto line = strokes("M0 0 A0 5 0 0 1 10 0");
  ASSERT_EQ(line.at(0).size(), 2u);
  // Flags written without separators.
  auto packed = strokes("M0 0a5 5 0 01 10 0");
  expect_point(packed.at(0).back(), 10, 0);
}

TEST(PathData, LoneMovetosDrawNothing) {
  EXPECT_TRUE(strokes("M1 1 M5 5").empty());
  EXPECT_TRUE(strokes("").empty());
  EXPECT_EQ(strokes("M1 1 L1 1").size(), 1u);  // a dot, drawn
}

TEST(PathData, MalformedDataIsRefusedWithItsPosition) {
  for (const char* bad : {"L1 1", "M1", "M1 1 L2", "M1 1 X3 3", "M0 0 A5 5 0 2 1 10 0", "M0 0 Z 5",
                          "M1 1 L2 2e999", "M 1 1 C 1 2 3"}) {
    try {
      strokes(bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const svg::PathDataError& e) {
      EXPECT_NE(std::string(e.what()).find("character"), std::string::npos) << e.what();
    }
  }
}

TEST(PathData, ToleranceIsInMillimetresAfterTheTransform) {
  // The same circle drawn 10 times larger by a transform gets more points, not coarser chords.
  svg::CurveBuilder small(0.02, 1'000'000), big(0.02, 1'000'000);
  big.set_transform(svg::Affine::scale(10, 10));
  svg::parse_path_data("M0 0 A5 5 0 0 1 10 0", small);
  svg::parse_path_data("M0 0 A5 5 0 0 1 10 0", big);
  const auto s = small.take_strokes(), b = big.take_strokes();
  EXPECT_GT(b.at(0).size(), 2 * s.at(0).size());
  for (const ink::Point& p : b[0]) EXPECT_NEAR(std::hypot(p.x - 50, p.y), 50, 1e-9);
}

}  // namespace
