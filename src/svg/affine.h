// 2-D affine transforms, and SVG's transform attribute ("translate(10) rotate(30 5 5) ...").
#pragma once
#include <stdexcept>
#include <string>

#include "flatten.h"

namespace svg {

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  static Affine translate(double tx, double ty) { return {1, 0, 0, 1, tx, ty}; }
  static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
  static Affine rotate_degrees(double degrees);  // about the origin; positive turns x toward y
  static Affine skew_x_degrees(double degrees);
  static Affine skew_y_degrees(double degrees);

  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // The largest factor this transform stretches any length by (its largest singular value): a
  // tolerance in output units divided by this is safe in input units.
  double max_scale() const;
};

// `outer * inner` applies inner first, then outer: SVG's "A B" on an element is A * B.
Affine operator*(const Affine& outer, const Affine& inner);

struct TransformError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Parses an SVG transform list; throws TransformError saying what is wrong.
Affine parse_transform(const std::string& text);

}  // namespace svg
