// The whole machine as physics: three axes, the pen against a paper that flexes, and the trace the
// pen leaves. Everything is driven from the coil pins; the mechanism never sees a command.
#pragma once
#include <stdint.h>

#include <array>
#include <cmath>

#include "axis_sim.h"
#include "ink/ink.h"
#include "machine/profile.h"
#include "trace_recorder.h"

namespace vm {

struct MechanismParams {
  std::array<AxisParams, 3> axes;
  double contact_z_mm = 10;     // Z at which the tip touches the paper at the Z screws
  machine::ZCompensation flex;  // the true flex: the paper is this much further away elsewhere
  double page_offset_x_mm = 0;  // the page's top-left corner in the machine frame
  double page_offset_y_mm = 0;
  double min_trace_step_mm = 0.01;  // trace points closer than this are merged
};

// The mechanism of a machine built to `profile`, with its carriage at `start_mm` (machine mm). The
// switches sit home_backoff_steps before each axis's 0, so that homing's back-off lands on about 0;
// the frame's hard stops are `stop_margin_mm` beyond the switch and beyond the travel.
MechanismParams mechanism_params(const machine::Profile& profile,
                                 const std::array<double, 3>& start_mm,
                                 double stop_margin_mm = 3.0);

struct MechanismStats {
  std::array<AxisStats, 3> axes;
  size_t strokes = 0;
  // The smallest gap between tip and paper (mm) seen while X or Y moved with the pen off the
  // paper: how close pen-up travel came to dragging ink. Infinite until the first such move.
  double min_travel_clearance_mm = INFINITY;
};

class Mechanism {
 public:
  explicit Mechanism(const MechanismParams& params);

  void set_coils(int axis, uint8_t in_bits, uint64_t now_us);
  // Moves a carriage by hand (a test, or a person pushing the carriage with the power off).
  void place(int axis, double carriage_mm, uint64_t now_us);
  bool limit_closed(int axis) const { return axes_.at(axis).switch_closed(); }
  // Z (downward) at which the tip reaches the paper at the carriage's current X, Y.
  double contact_z_here() const;
  bool pen_touching() const { return trace_.touching(); }
  double position_mm(int axis) const { return axes_.at(axis).carriage_mm(); }
  AxisSim& axis(int a) { return axes_.at(a); }  // for wiring faults; drive it through set_coils
  const AxisSim& axis(int a) const { return axes_.at(a); }

  ink::Ink trace() const { return trace_.ink(); }
  void clear_trace() { trace_.clear(); }
  uint64_t trace_revision() const { return trace_.revision(); }
  MechanismStats stats() const;
  const MechanismParams& params() const { return params_; }

 private:
  void record(uint64_t now_us);

  MechanismParams params_;
  std::array<AxisSim, 3> axes_;
  TraceRecorder trace_;
  double min_travel_clearance_mm_ = INFINITY;
};

}  // namespace vm
