#include "stroke_match.h"

#include <algorithm>
#include <cmath>

namespace bench {

namespace {

double to_segment(const ink::Point& p, const ink::Point& a, const ink::Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double gap(const ink::Point& a, const ink::Point& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

double distance_to_stroke(const ink::Stroke& a, const ink::Stroke& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0 : INFINITY;
  double worst = 0;
  for (const ink::Point& p : a) {
    double best = gap(p, b[0]);
    for (size_t i = 1; i < b.size(); ++i) best = std::min(best, to_segment(p, b[i - 1], b[i]));
    worst = std::max(worst, best);
  }
  return worst;
}

bool same_stroke(const ink::Stroke& a, const ink::Stroke& b, double tolerance_mm) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  return gap(a.front(), b.front()) <= tolerance_mm && gap(a.back(), b.back()) <= tolerance_mm &&
         distance_to_stroke(a, b) <= tolerance_mm && distance_to_stroke(b, a) <= tolerance_mm;
}

StrokeMatch match_strokes(const ink::Ink& reference, const ink::Ink& drawn, double tolerance_mm) {
  const std::vector<ink::Stroke>& ref = reference.strokes;
  StrokeMatch m;
  m.reference = ref.size();
  m.drawn = drawn.strokes.size();
  size_t next = 0;  // the reference stroke expected next
  for (const ink::Stroke& s : drawn.strokes) {
    if (next < ref.size() && same_stroke(ref[next], s, tolerance_mm)) {
      ++m.matched;
      ++next;
      continue;
    }
    if (next > 0 && same_stroke(ref[next - 1], s, tolerance_mm)) {
      ++m.doubled;
      continue;
    }
    // Strokes skipped: the drawn one is a later reference stroke.
    size_t k = next;
    while (k < ref.size() && !same_stroke(ref[k], s, tolerance_mm)) ++k;
    if (k < ref.size()) {
      m.lost += k - next;
      ++m.matched;
      next = k + 1;
    } else {
      ++m.extra;
    }
  }
  m.lost += ref.size() - next;
  return m;
}

}  // namespace bench
