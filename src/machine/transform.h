// Page millimetres to machine steps, as the paper does it: steps = (page mm + page offset) *
// steps_per_rev / lead. Z is the profile's pen height plus the flex compensation at that point.
// A job is checked against the machine's travel here, before a single byte is sent.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include "ink/ink.h"
#include "machine/job.h"
#include "machine/profile.h"

namespace machine {

// A point the machine cannot reach. The message names it in page mm and in machine steps.
struct BoundsError : std::runtime_error {
  BoundsError(const std::string& message, double x_mm, double y_mm, int stroke_index)
      : std::runtime_error(message), page_x_mm(x_mm), page_y_mm(y_mm), stroke(stroke_index) {}
  double page_x_mm, page_y_mm;
  int stroke;
};

struct TransformOptions {
  // Pen-down segments longer than this are cut so the Z compensation follows the pen.
  double max_segment_mm = 2.0;
  bool z_compensation = true;
  // Lifts only profile.pen.lift_clearance_mm clear of the paper, and the travel climbs to the
  // up height on the way (see build_job). Off: every lift goes straight to pen.up_z_mm, as the
  // paper's machine does.
  bool ramp_travel = true;
};

struct StepPoint {
  int32_t x = 0, y = 0, z = 0;
};

// Z millimetres per millimetre of XY on a ramped travel. At 1/2, Z moves fewer steps than the
// longer of X and Y in every direction (that one moves at least 1/sqrt(2) of the XY length), so
// the coordinated move still runs at X/Y's speed: the climb is free.
constexpr double kTravelSlope = 0.5;
// A ramped travel stays at least this far above contact_z_mm (see pen_clear_z_mm).
constexpr double kTravelAboveContactMm = 0.05;

class Transform {
 public:
  explicit Transform(const Profile& profile, TransformOptions options = {});

  // Absolute targets, each rounded to the nearest step on its own, so rounding never accumulates.
  int32_t x_steps(double page_x_mm) const;
  int32_t y_steps(double page_y_mm) const;
  int32_t z_steps(double z_mm) const;
  // Z (mm, downward) of the pen on the paper at a page point: down height + flex compensation.
  double pen_down_z_mm(double page_x_mm, double page_y_mm) const;
  double pen_up_z_mm() const { return profile_.pen.up_z_mm; }
  // Z (mm) a lift ends at and a drop starts from at a page point: lift_clearance_mm above the
  // paper there (flex included) but at least kTravelAboveContactMm above contact_z_mm, never
  // higher than the up height; the up height itself when ramp_travel is off or the clearance is 0.
  double pen_clear_z_mm(double page_x_mm, double page_y_mm) const;

  // The whole job for one page: per stroke a travel (pen up) to its start, a lower, the draw moves,
  // a lift. With ramp_travel the travel is up to three moves: climbing from the clearance height
  // to the up height, level, and down to the clearance height at the next stroke, each slope at
  // most kTravelSlope so that a short hop between letters stays low and costs no more time than
  // a level one. Throws BoundsError for the first point outside the machine's travel, and
  // std::invalid_argument for non-finite coordinates.
  Job build_job(const ink::Ink& page) const;

 private:
  void check(const StepPoint& p, double page_x, double page_y, int stroke) const;
  // How much lower than at the screws the paper lies at a page point (0 without compensation).
  double flex_mm(double page_x_mm, double page_y_mm) const;
  bool ramped() const { return options_.ramp_travel && profile_.pen.lift_clearance_mm > 0; }

  Profile profile_;
  TransformOptions options_;
};

}  // namespace machine
