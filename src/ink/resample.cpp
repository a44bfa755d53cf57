#include "ink/resample.h"

namespace ink {

Stroke resample_in_time(const Stroke& s, double rate) {
  if (s.size() < 2 || !(rate > 0) || !(s.back().t > s.front().t)) return s;
  Stroke out;
  out.push_back(s.front());
  const double step = 1 / rate;
  double next = s.front().t + step;
  for (size_t i = 1; i < s.size(); ++i) {
    const Point& a = s[i - 1];
    const Point& b = s[i];
    while (next < b.t) {
      const double f = b.t > a.t ? (next - a.t) / (b.t - a.t) : 1;
      out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), next});
      next += step;
    }
  }
  // The last sample may fall a moment before the stroke's end: keep the true end instead.
  if (out.size() > 1 && s.back().t - out.back().t < 0.25 * step) out.pop_back();
  out.push_back(s.back());
  return out;
}

bool has_time(const Ink& ink) {
  for (const Stroke& s : ink.strokes)
    if (s.size() > 1 && s.back().t > s.front().t) return true;
  return false;
}

}  // namespace ink
