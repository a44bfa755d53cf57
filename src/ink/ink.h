// Ink: what handwriting is before it becomes a machine job. Plain value types, in millimetres on
// the paper: x to the right, y DOWN (as in SVG), t in seconds from the start of the line (0 when
// unknown). An engine's single line has its baseline at y = 0 and starts near x = 0; a laid-out
// page has its origin at the page's top-left corner.
#pragma once
#include <string>
#include <vector>

namespace ink {

struct Point {
  double x = 0, y = 0, t = 0;
};

// One pen-down stroke: the pen touches the paper at the first point and lifts after the last.
using Stroke = std::vector<Point>;

struct Ink {
  std::string text;             // what the ink says, when known
  std::vector<Stroke> strokes;  // in drawing order
};

struct Box {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool empty = true;
  double width() const { return empty ? 0 : max_x - min_x; }
  double height() const { return empty ? 0 : max_y - min_y; }
};

Box bounds(const Ink& ink);
double pen_down_length(const Ink& ink);  // mm of line drawn
size_t point_count(const Ink& ink);
void translate(Ink& ink, double dx, double dy);
void scale(Ink& ink, double factor);  // about the origin; t unchanged

}  // namespace ink
