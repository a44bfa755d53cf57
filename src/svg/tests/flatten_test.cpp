#include "svg/flatten.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Flatten, ArcChordsStayWithinTolerance) {
  for (double r : {0.5, 5.0, 80.0}) {
    for (double tol : {0.002, 0.02, 0.2}) {
      std::vector<svg::Vec2> pts;
      svg::flatten_circular_arc({3, 4}, r, 0.3, 2 * kPi, tol, pts);
      svg::Vec2 prev{3 + r * std::cos(0.3), 4 + r * std::sin(0.3)};
      for (const svg::Vec2& p : pts) {
        EXPECT_NEAR(std::hypot(p.x - 3, p.y - 4), r, 1e-9);
        // The chord's midpoint is where the arc is farthest from it.
        const double mx = (prev.x + p.x) / 2 - 3, my = (prev.y + p.y) / 2 - 4;
        EXPECT_LE(r - std::hypot(mx, my), tol + 1e-12) << "r " << r << " tol " << tol;
        prev = p;
      }
      EXPECT_NEAR(pts.back().x, 3 + r * std::cos(0.3), 1e-9);
    }
  }
}

TEST(Flatten, CubicStaysNearTheCurveAndEndsAtItsEnd) {
  const svg::Vec2 p0{0, 0}, p1{10, 30}, p2{40, -20}, p3{50, 10};
  auto at = [&](double t) {
    const double u = 1 - t;
    return svg::Vec2{
        u * u * u * p0.x + 3 * u * u * t * p1.x + 3 * u * t * t * p2.x + t * t * t * p3.x,
        u * u * u * p0.y + 3 * u * u * t * p1.y + 3 * u * t * t * p2.y + t * t * t * p3.y};
  };
  std::vector<svg::Vec2> pts;
  svg::flatten_cubic(p0, p1, p2, p3, 0.02, pts);
  ASSERT_GT(pts.size(), 10u);
  EXPECT_DOUBLE_EQ(pts.back().x, 50);
  EXPECT_DOUBLE_EQ(pts.back().y, 10);
  // Every curve point is within tolerance of the polyline (checked densely against the nearest
  // segment).
  std::vector<svg::Vec2> poly{p0};
  poly.insert(poly.end(), pts.begin(), pts.end());
  for (int k = 0; k <= 1000; ++k) {
    const svg::Vec2 c = at(k / 1000.0);
    double best = 1e9;
    for (size_t i = 1; i < poly.size(); ++i) {
      const double dx = poly[i].x - poly[i - 1].x, dy = poly[i].y - poly[i - 1].y;
      double t = ((c.x - poly[i - 1].x) * dx + (c.y - poly[i - 1].y) * dy) / (dx * dx + dy * dy);
      t = std::max(0.0, std::min(1.0, t));
      best = std::min(best, std::hypot(poly[i - 1].x + t * dx - c.x, poly[i - 1].y + t * dy - c.y));
    }
    EXPECT_LE(best, 0.02);
  }
}

TEST(Flatten, StraightQuadraticIsOneSegmentAndHugeCurvesAreCapped) {
  std::vector<svg::Vec2> pts;
  svg::flatten_quadratic({0, 0}, {1, 1}, {2, 2}, 0.02, pts);
  EXPECT_EQ(pts.size(), 1u);
  pts.clear();
  svg::flatten_cubic({0, 0}, {1e9, 1e9}, {-1e9, 1e9}, {0, 1}, 1e-6, pts);
  EXPECT_LE(pts.size(), static_cast<size_t>(svg::kMaxSegmentsPerCurve));
}

}  // namespace
