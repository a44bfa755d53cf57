#include "curve_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace svg {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxCoordinateMm = 1e6;

double angle_between(double ux, double uy, double vx, double vy) {
  return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
}
}  // namespace

CurveBuilder::CurveBuilder(double tolerance_mm, size_t max_points)
    : tolerance_mm_(tolerance_mm), max_points_(max_points) {}

void CurveBuilder::set_transform(const Affine& to_mm) {
  end_subpath();
  to_mm_ = to_mm;
}

void CurveBuilder::emit(Vec2 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > kMaxCoordinateMm ||
      std::abs(p.y) > kMaxCoordinateMm) {
    throw std::range_error("a coordinate is beyond a kilometre or not a number");
  }
  if (!stroke_.empty()) {
    const ink::Point& last = stroke_.back();
    if (std::abs(last.x - p.x) < 1e-9 && std::abs(last.y - p.y) < 1e-9) return;
  }
  if (++points_ > max_points_) {
    throw std::length_error("more than " + std::to_string(max_points_) + " points");
  }
  stroke_.push_back({p.x, p.y, 0});
}

void CurveBuilder::move_to(Vec2 p) {
  end_subpath();
  current_ = start_ = p;
  open_ = true;
}

void CurveBuilder::begin_if_needed() {
  if (!open_) {  // a drawing command with no moveto starts at the origin (SVG refuses; we are kind)
    current_ = start_ = {0, 0};
    open_ = true;
  }
  if (!drawing_) {
    drawing_ = true;
    emit_local(current_);
  }
}

void CurveBuilder::line_to(Vec2 p) {
  begin_if_needed();
  emit_local(p);
  current_ = p;
}

void CurveBuilder::quad_to(Vec2 c, Vec2 end) {
  begin_if_needed();
  // Béziers stay Béziers under an affine map: flatten in millimetres, against the real tolerance.
  std::vector<Vec2> pts;
  flatten_quadratic(to_mm_.apply(current_), to_mm_.apply(c), to_mm_.apply(end), tolerance_mm_, pts);
  for (const Vec2& p : pts) emit(p);
  current_ = end;
}

void CurveBuilder::cubic_to(Vec2 c1, Vec2 c2, Vec2 end) {
  begin_if_needed();
  std::vector<Vec2> pts;
  flatten_cubic(to_mm_.apply(current_), to_mm_.apply(c1), to_mm_.apply(c2), to_mm_.apply(end),
                tolerance_mm_, pts);
  for (const Vec2& p : pts) emit(p);
  current_ = end;
}

void CurveBuilder::emit_ellipse(Vec2 c, double rx, double ry, double phi, double theta0,
                                double dtheta) {
  // An ellipse is flattened in the element's coordinates; the step is chosen for the largest radius
  // as it will be in millimetres, which bounds the chord error everywhere on it.
  const double radius_mm = std::max(rx, ry) * to_mm_.max_scale();
  const int n = circular_arc_segments(radius_mm, dtheta, tolerance_mm_);
  const double cp = std::cos(phi), sp = std::sin(phi);
  for (int i = 1; i < n; ++i) {  // the caller adds the end point, exactly
    const double t = theta0 + dtheta * i / n, ct = std::cos(t), st = std::sin(t);
    emit_local({c.x + rx * cp * ct - ry * sp * st, c.y + rx * sp * ct + ry * cp * st});
  }
}

// The endpoint-to-centre conversion of SVG 1.1 appendix F.6.5, with its out-of-range rules: zero
// radius is a line, radii too small are scaled up until the arc fits.
void CurveBuilder::arc_to(double rx, double ry, double rotation, bool large_arc, bool sweep,
                          Vec2 end) {
  begin_if_needed();
  const Vec2 start = current_;
  if (std::abs(start.x - end.x) < 1e-12 && std::abs(start.y - end.y) < 1e-12) return;
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx < 1e-12 || ry < 1e-12) {
    line_to(end);
    return;
  }
  const double phi = rotation * kPi / 180, cp = std::cos(phi), sp = std::sin(phi);
  const double hx = (start.x - end.x) / 2, hy = (start.y - end.y) / 2;
  const double x1 = cp * hx + sp * hy, y1 = -sp * hx + cp * hy;
  const double lambda = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  double coef = std::sqrt(std::max(0.0, num / den));
  if (large_arc == sweep) coef = -coef;
  const double cx1 = coef * rx * y1 / ry, cy1 = -coef * ry * x1 / rx;
  const Vec2 centre{cp * cx1 - sp * cy1 + (start.x + end.x) / 2,
                    sp * cx1 + cp * cy1 + (start.y + end.y) / 2};
  const double ux = (x1 - cx1) / rx, uy = (y1 - cy1) / ry;
  const double vx = (-x1 - cx1) / rx, vy = (-y1 - cy1) / ry;
  const double theta1 = angle_between(1, 0, ux, uy);
  double dtheta = angle_between(ux, uy, vx, vy);
  if (!sweep && dtheta > 0) dtheta -= 2 * kPi;
  if (sweep && dtheta < 0) dtheta += 2 * kPi;
  emit_ellipse(centre, rx, ry, phi, theta1, dtheta);
  emit_local(end);
  current_ = end;
}

void CurveBuilder::ellipse(Vec2 c, double rx, double ry) {
  move_to({c.x + rx, c.y});
  begin_if_needed();
  emit_ellipse(c, rx, ry, 0, 0, 2 * kPi);
  close();  // the last chord, back to the start
}

void CurveBuilder::close() {
  if (open_) {
    begin_if_needed();
    emit_local(start_);
    current_ = start_;
  }
  end_subpath();
  // After Z the next command starts from the subpath's start.
  open_ = true;
}

void CurveBuilder::end_subpath() {
  if (drawing_ && !stroke_.empty()) strokes_.push_back(std::move(stroke_));
  stroke_.clear();
  drawing_ = false;
  open_ = false;
}

std::vector<ink::Stroke> CurveBuilder::take_strokes() {
  end_subpath();
  return std::move(strokes_);
}

}  // namespace svg
