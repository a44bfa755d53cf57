// Turns drawing commands in an element's own coordinates (lines, Béziers, SVG arcs, ellipses) into
// pen strokes in millimetres: the element's transform is applied and curves are flattened so that
// no chord strays more than the tolerance (in mm, after the transform) from the curve.
#pragma once
#include <cstddef>
#include <vector>

#include "affine.h"
#include "flatten.h"
#include "ink/ink.h"
#include "path_sink.h"

namespace svg {

class CurveBuilder : public PathSink {
 public:
  // Throws std::length_error past max_points, std::range_error for coordinates that are not finite
  // or beyond a kilometre.
  CurveBuilder(double tolerance_mm, size_t max_points);

  void set_transform(const Affine& to_mm);  // for the commands that follow
  void move_to(Vec2 p) override;
  void line_to(Vec2 p) override;
  void quad_to(Vec2 control, Vec2 end) override;
  void cubic_to(Vec2 control1, Vec2 control2, Vec2 end) override;
  void arc_to(double rx, double ry, double x_axis_rotation_degrees, bool large_arc, bool sweep,
              Vec2 end) override;
  // A whole ellipse (no rotation), starting at (cx + rx, cy) and turning toward +y.
  void ellipse(Vec2 centre, double rx, double ry);
  void close() override;  // back to the subpath's start, and the stroke ends
  void end_subpath();

  Vec2 current() const { return current_; }  // in the element's coordinates
  Vec2 subpath_start() const { return start_; }

  size_t points() const { return points_; }
  std::vector<ink::Stroke> take_strokes();

 private:
  void emit(Vec2 mm);  // a point already in millimetres
  void emit_local(Vec2 p) { emit(to_mm_.apply(p)); }
  void begin_if_needed();
  // Points on an ellipse centred at c with radii rx, ry rotated by phi, at theta0 + dtheta * i / n
  // for 0 < i < n (neither end).
  void emit_ellipse(Vec2 c, double rx, double ry, double phi, double theta0, double dtheta);

  double tolerance_mm_;
  size_t max_points_;
  size_t points_ = 0;
  Affine to_mm_;
  Vec2 current_, start_;
  bool open_ = false;     // a moveto has been given
  bool drawing_ = false;  // the subpath has a segment (so it is a stroke, even of zero length)
  ink::Stroke stroke_;
  std::vector<ink::Stroke> strokes_;
};

}  // namespace svg
