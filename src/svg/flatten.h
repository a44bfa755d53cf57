// Curves to polylines, close enough for the machine: every chord stays within `tolerance` (mm) of
// the curve it replaces. Shared by the G-code reader (arcs) and the SVG reader (Béziers and arcs).
#pragma once
#include <cstddef>
#include <vector>

namespace svg {

struct Vec2 {
  double x = 0, y = 0;
};

// No single curve is cut into more pieces than this, whatever its size and the tolerance: a curve
// kilometres long at 0.02 mm would otherwise make millions of points.
constexpr int kMaxSegmentsPerCurve = 1 << 16;

// Each appends the points after the start point (the caller already has it), ending exactly at the
// end point.
void flatten_quadratic(Vec2 p0, Vec2 p1, Vec2 p2, double tolerance, std::vector<Vec2>& out);
void flatten_cubic(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance, std::vector<Vec2>& out);
// A cubic cut into `pieces` equal steps of its parameter (at least one), by de Casteljau: for a
// reader that chooses the count itself rather than by a tolerance (the stroke fonts).
void flatten_cubic_in_pieces(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, int pieces,
                             std::vector<Vec2>& out);
// A circular arc about `center` from angle `start` (radians, atan2 convention of the coordinates
// given) through `sweep` radians (positive: increasing angle).
void flatten_circular_arc(Vec2 center, double radius, double start, double sweep, double tolerance,
                          std::vector<Vec2>& out);
// How many equal chords keep a circular arc of this radius and sweep within tolerance.
int circular_arc_segments(double radius, double sweep, double tolerance);

}  // namespace svg
