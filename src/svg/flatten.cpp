#include "flatten.h"

#include <algorithm>
#include <cmath>

namespace svg {

namespace {

constexpr double kPi = 3.14159265358979323846;

int clamp_segments(double n) {
  if (!(n >= 1)) return 1;  // also catches NaN
  return static_cast<int>(std::min<double>(std::ceil(n), kMaxSegmentsPerCurve));
}

double length(Vec2 v) {
  return std::hypot(v.x, v.y);
}

}  // namespace

// Uniform steps with a count from the curve's second derivative: a polyline through n equal
// parameter steps deviates at most max|B''| / (8 n^2) from the curve, so no recursion and no
// guessing, and the same curve always gets the same points.
void flatten_quadratic(Vec2 p0, Vec2 p1, Vec2 p2, double tolerance, std::vector<Vec2>& out) {
  const double second = 2 * length({p0.x - 2 * p1.x + p2.x, p0.y - 2 * p1.y + p2.y});
  const int n = clamp_segments(std::sqrt(second / (8 * tolerance)));
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n, u = 1 - t;
    out.push_back({u * u * p0.x + 2 * u * t * p1.x + t * t * p2.x,
                   u * u * p0.y + 2 * u * t * p1.y + t * t * p2.y});
  }
  out.push_back(p2);
}

void flatten_cubic(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance, std::vector<Vec2>& out) {
  const double d1 = length({p0.x - 2 * p1.x + p2.x, p0.y - 2 * p1.y + p2.y});
  const double d2 = length({p1.x - 2 * p2.x + p3.x, p1.y - 2 * p2.y + p3.y});
  const double second = 6 * std::max(d1, d2);  // bounds |B''(t)| over [0, 1]
  const int n = clamp_segments(std::sqrt(second / (8 * tolerance)));
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n, u = 1 - t;
    const double a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
    out.push_back(
        {a * p0.x + b * p1.x + c * p2.x + d * p3.x, a * p0.y + b * p1.y + c * p2.y + d * p3.y});
  }
  out.push_back(p3);
}

void flatten_cubic_in_pieces(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, int pieces,
                             std::vector<Vec2>& out) {
  auto lerp = [](Vec2 a, Vec2 b, double t) {
    return Vec2{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
  };
  const int n = std::max(1, pieces);
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Vec2 a = lerp(p0, p1, t), b = lerp(p1, p2, t), c = lerp(p2, p3, t);
    const Vec2 d = lerp(a, b, t), e = lerp(b, c, t);
    out.push_back(lerp(d, e, t));
  }
}

int circular_arc_segments(double radius, double sweep, double tolerance) {
  const double r = std::abs(radius), s = std::abs(sweep);
  // At least one chord per 45 degrees, so a tiny circle is still round-ish rather than a line.
  double n = s / (kPi / 4);
  if (r > tolerance) {
    const double max_step = 2 * std::acos(1 - tolerance / r);  // chord whose sagitta is tolerance
    n = std::max(n, s / max_step);
  }
  return clamp_segments(n);
}

void flatten_circular_arc(Vec2 center, double radius, double start, double sweep, double tolerance,
                          std::vector<Vec2>& out) {
  const int n = circular_arc_segments(radius, sweep, tolerance);
  for (int i = 1; i <= n; ++i) {
    const double a = start + sweep * i / n;
    out.push_back({center.x + radius * std::cos(a), center.y + radius * std::sin(a)});
  }
}

}  // namespace svg
