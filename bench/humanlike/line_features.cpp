#include "line_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "style_measure.h"

namespace humanlike {
namespace {

double stroke_length(const ink::Stroke& s) {
  double len = 0;
  for (size_t i = 1; i < s.size(); ++i) len += std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
  return len;
}

// The angle in [0, pi] between the directions a->b and b->c.
double turn(const ink::Point& a, const ink::Point& b, const ink::Point& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

ink::Stroke resample(const ink::Stroke& stroke, double spacing) {
  ink::Stroke out;
  if (stroke.empty()) return out;
  out.push_back(stroke[0]);
  double carried = 0;  // path since the last point emitted
  for (size_t i = 1; i < stroke.size(); ++i) {
    const ink::Point a = stroke[i - 1], b = stroke[i];
    const double seg = std::hypot(b.x - a.x, b.y - a.y);
    double at = spacing - carried;  // distance along this segment of the next point
    while (at <= seg) {
      const double f = seg > 0 ? at / seg : 0;
      out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.t + f * (b.t - a.t)});
      at += spacing;
    }
    carried = seg - (at - spacing);
  }
  return out;
}

Features line_features(const ink::Ink& line, double x_height_mm) {
  Features f{};
  const style_bench::Features style = style_bench::line_features(line, x_height_mm);
  std::copy(style.begin(), style.end(), f.begin());

  const double xh = x_height_mm, step = kSpacingXh * xh;
  const size_t k = size_t(std::lround(kChordXh / kSpacingXh));
  double turning = 0, path = 0, down_time = 0;
  size_t corners = 0;
  std::vector<double> lengths;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const ink::Stroke& s : line.strokes) {
    const double len = stroke_length(s);
    lengths.push_back(len / xh);
    if (!s.empty()) down_time += s.back().t - s.front().t;
    for (const ink::Point& p : s) t_min = std::min(t_min, p.t), t_max = std::max(t_max, p.t);
    const ink::Stroke r = resample(s, step);
    path += double(r.size() > 0 ? r.size() - 1 : 0) * step;
    for (size_t i = 1; i + 1 < r.size(); ++i) turning += turn(r[i - 1], r[i], r[i + 1]);
    // A corner turns by more than 90 degrees between the chords k points either side; the
    // points of one corner form a run, counted once.
    bool in_corner = false;
    for (size_t i = k; i + k < r.size(); ++i) {
      const bool sharp = turn(r[i - k], r[i], r[i + k]) > M_PI / 2;
      corners += sharp && !in_corner;
      in_corner = sharp;
    }
  }
  const double path_xh = path / xh;
  f[kCurvature] = path_xh > 0 ? turning / path_xh : 0;
  f[kSharpTurns] = path_xh > 0 ? double(corners) / path_xh : 0;
  f[kStrokeLength] = median(lengths);
  f[kSpeed] = (t_max > t_min && down_time > 0) ? ink::pen_down_length(line) / xh / down_time
                                               : std::numeric_limits<double>::quiet_NaN();
  return f;
}

void stamp_times(ink::Ink& line, double rate_hz) {
  size_t n = 0;
  for (ink::Stroke& s : line.strokes)
    for (ink::Point& p : s) p.t = double(n++) / rate_hz;
}

}  // namespace humanlike
