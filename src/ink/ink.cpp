#include "ink.h"

#include <algorithm>
#include <cmath>

namespace ink {

Box bounds(const Ink& ink) {
  Box b;
  for (const Stroke& s : ink.strokes) {
    for (const Point& p : s) {
      if (b.empty) {
        b = {p.x, p.y, p.x, p.y, false};
        continue;
      }
      b.min_x = std::min(b.min_x, p.x);
      b.min_y = std::min(b.min_y, p.y);
      b.max_x = std::max(b.max_x, p.x);
      b.max_y = std::max(b.max_y, p.y);
    }
  }
  return b;
}

double pen_down_length(const Ink& ink) {
  double total = 0;
  for (const Stroke& s : ink.strokes) {
    for (size_t i = 1; i < s.size(); ++i)
      total += std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
  }
  return total;
}

size_t point_count(const Ink& ink) {
  size_t n = 0;
  for (const Stroke& s : ink.strokes) n += s.size();
  return n;
}

void translate(Ink& ink, double dx, double dy) {
  for (Stroke& s : ink.strokes) {
    for (Point& p : s) {
      p.x += dx;
      p.y += dy;
    }
  }
}

void scale(Ink& ink, double factor) {
  for (Stroke& s : ink.strokes) {
    for (Point& p : s) {
      p.x *= factor;
      p.y *= factor;
    }
  }
}

}  // namespace ink
