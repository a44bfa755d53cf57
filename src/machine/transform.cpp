#include "transform.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace machine {

namespace {

int32_t round_steps(double mm, double steps_per_mm) {
  return static_cast<int32_t>(std::lround(mm * steps_per_mm));
}

}  // namespace

Transform::Transform(const Profile& profile, TransformOptions options)
    : profile_(profile), options_(options) {
  if (!(options_.max_segment_mm > 0)) {
    throw std::invalid_argument("max segment length must be positive");
  }
}

int32_t Transform::x_steps(double page_x_mm) const {
  return round_steps(page_x_mm + profile_.page_offset_x_mm, profile_.axes[0].steps_per_mm());
}

int32_t Transform::y_steps(double page_y_mm) const {
  return round_steps(page_y_mm + profile_.page_offset_y_mm, profile_.axes[1].steps_per_mm());
}

int32_t Transform::z_steps(double z_mm) const {
  return round_steps(z_mm, profile_.axes[2].steps_per_mm());
}

double Transform::flex_mm(double page_x_mm, double page_y_mm) const {
  if (!options_.z_compensation) return 0;
  // The screws are placed in the machine frame, so the ReLU sees machine millimetres.
  return profile_.z_compensation.offset_at(page_x_mm + profile_.page_offset_x_mm,
                                           page_y_mm + profile_.page_offset_y_mm);
}

double Transform::pen_down_z_mm(double page_x_mm, double page_y_mm) const {
  return profile_.pen.down_z_mm + flex_mm(page_x_mm, page_y_mm);
}

double Transform::pen_clear_z_mm(double page_x_mm, double page_y_mm) const {
  const double up = profile_.pen.up_z_mm;
  if (!ramped()) return up;
  // The paper there, flex included; but never within kTravelAboveContactMm of contact_z_mm, the
  // height at the screws, which is how a reader of the G-code export (and `penscript plot`) tells
  // a travel from drawing. Where the flex puts the paper lower the pen then clears it by more.
  const double paper = profile_.pen.contact_z_mm + flex_mm(page_x_mm, page_y_mm);
  return std::max(up, std::min(paper - profile_.pen.lift_clearance_mm,
                               profile_.pen.contact_z_mm - kTravelAboveContactMm));
}

void Transform::check(const StepPoint& p, double page_x, double page_y, int stroke) const {
  const int32_t v[3] = {p.x, p.y, p.z};
  const char* names[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a) {
    const int32_t max = profile_.axes[a].max_steps();
    if (v[a] >= 0 && v[a] <= max) continue;
    std::ostringstream msg;
    msg << "stroke " << stroke << ": point (" << page_x << ", " << page_y
        << ") mm on the page is at machine X:" << p.x << " Y:" << p.y << " Z:" << p.z
        << " steps, outside the " << names[a] << " travel 0.." << max << " steps (0.."
        << profile_.axes[a].travel_mm << " mm) of profile '" << profile_.name << "'";
    throw BoundsError(msg.str(), page_x, page_y, stroke);
  }
}

Job Transform::build_job(const ink::Ink& page) const {
  Job job;
  for (int a = 0; a < 3; ++a) job.steps_per_mm[a] = profile_.axes[a].steps_per_mm();
  job.page_offset_mm[0] = profile_.page_offset_x_mm;
  job.page_offset_mm[1] = profile_.page_offset_y_mm;
  // Where the pen is, in page mm and Z mm, and in steps: homed at the machine's origin.
  double px = -profile_.page_offset_x_mm, py = -profile_.page_offset_y_mm, pz = 0;
  StepPoint at{0, 0, 0};
  auto emit_mm = [&](double x, double y, double z, MoveKind kind, int stroke) {
    const StepPoint p{x_steps(x), y_steps(y), z_steps(z)};
    check(p, x, y, stroke);
    px = x, py = y, pz = z;
    // A target equal to where the pen already is would be a MOVE that does nothing.
    if (p.x == at.x && p.y == at.y && p.z == at.z && !job.moves.empty()) return;
    job.moves.push_back(Move{p.x, p.y, p.z, kind, stroke});
    at = p;
  };
  // Pen-up travel to (x, y) arriving at Z z_end: along the XY line, Z is the highest of the up
  // height (or the start, if that is higher, as at home), the start's Z climbing by kTravelSlope
  // per mm, and the end's Z the same backwards: a trapezoid, or a triangle for a short hop.
  auto travel = [&](double x, double y, double z_end, int stroke) {
    const double x0 = px, y0 = py, z0 = pz, d = std::hypot(x - x0, y - y0);
    auto piece = [&](double t, double z) {  // t: mm along the XY line from (x0, y0)
      emit_mm(x0 + (x - x0) * t / d, y0 + (y - y0) * t / d, z, MoveKind::kTravel, stroke);
    };
    const double s = kTravelSlope, top = std::min(profile_.pen.up_z_mm, z0);
    // A hop too short to change height at the slope goes straight (Z is then the longest axis).
    if (d > 0 && std::fabs(z_end - z0) < s * d) {
      const double t1 = (z0 - top) / s, t2 = d - (z_end - top) / s;
      if (t1 <= t2) {
        if (t1 > 0) piece(t1, top);
        if (t2 > t1) piece(t2, top);
      } else {
        const double t = (z0 - z_end + s * d) / (2 * s);
        piece(t, z0 - s * t);
      }
    }
    emit_mm(x, y, z_end, MoveKind::kTravel, stroke);
  };
  int stroke_index = 0;
  for (const ink::Stroke& stroke : page.strokes) {
    if (stroke.empty()) continue;
    for (const ink::Point& q : stroke) {
      if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
        throw std::invalid_argument("stroke " + std::to_string(stroke_index) +
                                    " has a point that is not a finite number");
      }
    }
    const int s = stroke_index++;
    const ink::Point& first = stroke.front();
    if (ramped()) {
      travel(first.x, first.y, pen_clear_z_mm(first.x, first.y), s);
    } else {
      emit_mm(first.x, first.y, pen_up_z_mm(), MoveKind::kTravel, s);
    }
    emit_mm(first.x, first.y, pen_down_z_mm(first.x, first.y), MoveKind::kLower, s);
    for (size_t i = 1; i < stroke.size(); ++i) {
      const ink::Point& a = stroke[i - 1];
      const ink::Point& b = stroke[i];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / options_.max_segment_mm)));
      for (int k = 1; k <= pieces; ++k) {
        const double f = static_cast<double>(k) / pieces;
        const double x = a.x + (b.x - a.x) * f, y = a.y + (b.y - a.y) * f;
        emit_mm(x, y, pen_down_z_mm(x, y), MoveKind::kDraw, s);
      }
    }
    const ink::Point& last = stroke.back();
    emit_mm(last.x, last.y, pen_clear_z_mm(last.x, last.y), MoveKind::kLift, s);
  }
  job.strokes = static_cast<size_t>(stroke_index);
  return job;
}

}  // namespace machine
