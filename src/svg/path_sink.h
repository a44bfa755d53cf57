// Where parsed path data goes, command by command in the path's own coordinates: the curve builder
// (drawings, flattened to a tolerance in mm) or a reader with its own rule for cutting curves (the
// stroke fonts, src/synth/font/svg_font.cpp). The parser resolves relative coordinates, implicit
// repeats and the reflected control points of S and T before calling these.
#pragma once
#include "flatten.h"

namespace svg {

class PathSink {
 public:
  virtual ~PathSink() = default;
  virtual void move_to(Vec2 p) = 0;
  virtual void line_to(Vec2 p) = 0;
  virtual void quad_to(Vec2 control, Vec2 end) = 0;
  virtual void cubic_to(Vec2 control1, Vec2 control2, Vec2 end) = 0;
  // SVG's endpoint arc (the path command A), radii and angle as written.
  virtual void arc_to(double rx, double ry, double x_axis_rotation_degrees, bool large_arc,
                      bool sweep, Vec2 end) = 0;
  virtual void close() = 0;  // back to the subpath's start
};

}  // namespace svg
