#include "gcode_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace machine {

namespace {

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  return s == "-0.000" ? "0.000" : s;
}

// Full speed of an axis in mm/min, the unit GRBL's F word uses.
double mm_per_min(const AxisProfile& a) {
  return a.max_rate / a.steps_per_mm() * 60.0;
}

}  // namespace

std::string job_to_gcode(const Job& job, const Profile& profile,
                         const GcodeExportOptions& options) {
  const JobSummary s = job.summary();
  const long xy_feed =
      std::lround(std::min(mm_per_min(profile.axes[0]), mm_per_min(profile.axes[1])));
  const long z_feed = std::lround(mm_per_min(profile.axes[2]));
  const double z_up = profile.pen.up_z_mm;
  std::ostringstream out;
  out << "; penscript job for profile '" << profile.name << "': " << s.moves << " moves, "
      << s.strokes << " strokes, " << mm(s.pen_down_mm) << " mm pen-down, " << mm(s.travel_mm)
      << " mm travel\n";
  out << "; page millimetres: X right, Y down from the page's top-left corner\n";
  if (options.servo) {
    out << "; pen: servo, M3 S" << options.servo_down << " down, M5 up\n";
  } else {
    out << "; pen: Z in mm growing down toward the paper; it touches at Z"
        << mm(profile.pen.contact_z_mm) << "\n";
  }
  out << "G21\nG90\n";
  auto dwell = [&] {
    if (options.servo_dwell_s > 0) out << "G4 P" << mm(options.servo_dwell_s) << "\n";
  };
  if (options.servo) {
    out << "M5\n";
    dwell();
  } else {
    out << "G0 Z" << mm(z_up) << "\n";
  }
  for (const Move& m : job.moves) {
    const std::string x = mm(job.page_x_mm(m)), y = mm(job.page_y_mm(m)), z = mm(job.z_mm(m));
    switch (m.kind) {
      case MoveKind::kTravel:
        // A ramped travel climbs and descends on the way (transform.h); a servo pen only lifts.
        out << "G0 X" << x << " Y" << y;
        if (!options.servo) out << " Z" << z;
        out << "\n";
        break;
      case MoveKind::kLower:
        if (options.servo) {
          out << "M3 S" << options.servo_down << "\n";
          dwell();
        } else {
          out << "G1 Z" << z << " F" << z_feed << "\n";
        }
        break;
      case MoveKind::kDraw:
        out << "G1 X" << x << " Y" << y;
        // The flex compensation changes Z along the stroke; a servo pen cannot follow it.
        if (!options.servo) out << " Z" << z;
        out << " F" << xy_feed << "\n";
        break;
      case MoveKind::kLift:
        if (options.servo) {
          out << "M5\n";
          dwell();
        } else {
          out << "G0 Z" << z << "\n";
        }
        break;
    }
  }
  out << "M2\n";
  return out.str();
}

}  // namespace machine
