#include "mechanism.h"

#include <algorithm>

namespace vm {

MechanismParams mechanism_params(const machine::Profile& profile,
                                 const std::array<double, 3>& start_mm, double stop_margin_mm) {
  MechanismParams m;
  for (int a = 0; a < 3; ++a) {
    const machine::AxisProfile& ap = profile.axes[a];
    AxisParams& p = m.axes[a];
    p.steps_per_mm = ap.steps_per_mm();
    p.backlash_mm = ap.backlash_mm;
    p.switch_mm = -ap.home_backoff_steps / p.steps_per_mm;
    p.hard_min_mm = p.switch_mm - stop_margin_mm;
    p.hard_max_mm = ap.travel_mm + stop_margin_mm;
    p.start_mm = start_mm[a];
  }
  m.contact_z_mm = profile.pen.contact_z_mm;
  m.flex = profile.z_compensation;
  m.page_offset_x_mm = profile.page_offset_x_mm;
  m.page_offset_y_mm = profile.page_offset_y_mm;
  return m;
}

Mechanism::Mechanism(const MechanismParams& params)
    : params_(params),
      axes_{AxisSim(params.axes[0]), AxisSim(params.axes[1]), AxisSim(params.axes[2])},
      trace_(params.min_trace_step_mm) {
  record(0);  // the pen may already rest on the paper at power-on
}

double Mechanism::contact_z_here() const {
  return params_.contact_z_mm + params_.flex.offset_at(position_mm(0), position_mm(1));
}

void Mechanism::set_coils(int axis, uint8_t in_bits, uint64_t now_us) {
  if (!axes_.at(axis).set_coils(in_bits, now_us)) return;
  record(now_us);
  if (axis != 2 && !pen_touching()) {
    min_travel_clearance_mm_ =
        std::min(min_travel_clearance_mm_, contact_z_here() - position_mm(2));
  }
}

void Mechanism::place(int axis, double carriage_mm, uint64_t now_us) {
  axes_.at(axis).place(carriage_mm);
  record(now_us);
}

void Mechanism::record(uint64_t now_us) {
  const bool touching = position_mm(2) >= contact_z_here();
  trace_.update(position_mm(0) - params_.page_offset_x_mm,
                position_mm(1) - params_.page_offset_y_mm, touching,
                static_cast<double>(now_us) * 1e-6);
}

MechanismStats Mechanism::stats() const {
  MechanismStats s;
  for (int a = 0; a < 3; ++a) s.axes[a] = axes_[a].stats();
  s.strokes = trace_.stroke_count();
  s.min_travel_clearance_mm = min_travel_clearance_mm_;
  return s;
}

}  // namespace vm
