// Speed: the paper's maximum speed (a long straight move, measured from the virtual machine's
// trace), and the time to write a fixed A5 page with the look-ahead planner against the paper's
// stop-and-go at the same maximum rate and acceleration, against the physical lower bound.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "ink/ink.h"
#include "machine/profile.h"
#include "machine/transform.h"
#include "shaping.h"
#include "synth/engine.h"
#include "vm_run.h"

namespace bench {

struct SpeedOptions {
  std::string engine = "font";
  synth::Options synth;
  bool tiny = false;  // one short line instead of the A5 page (the smoke test)
  Shaping shaping;
  bool compensate_backlash = false;  // both planners' page runs take up the profile's backlash
  bool ramp_travel = true;           // machine::TransformOptions::ramp_travel for both planners
  std::string out_dir;
};

nlohmann::json run_speed(const machine::Profile& profile, const SpeedOptions& options);

// The highest speed (mm/s) over any stretch of at least `window_mm` of the trace's strokes.
double max_trace_speed(const ink::Ink& trace, double window_mm);

// Page time on the VM (simulated) with `planner`, plus its lower bound and underruns.
struct PageTiming {
  double time_s = 0, lower_bound_s = 0, estimate_s = 0;
  size_t underruns = 0, moves = 0;
  double pen_down_mm = 0, travel_mm = 0;
  double min_travel_clearance_mm = 0;  // closest pen-up travel came to the paper (VM)
  vm::JunctionStats junctions;
  ink::Ink trace;
};
PageTiming time_page(const ink::Ink& page, const machine::Profile& profile,
                     const VmRunOptions& options = {},
                     const machine::TransformOptions& transform = {});

// The junctions of a run as JSON: how many were taken at rest and why, by turn angle, and the
// largest change of each axis's rate at any of them (steps/s).
nlohmann::json junctions_json(const vm::JunctionStats& s);
// The largest change of any axis's rate at a junction, and whether every axis stayed within its
// profile jerk (with a rounding margin of 0.1 %).
double max_rate_jump(const vm::JunctionStats& s);
bool rate_jumps_within_jerk(const vm::JunctionStats& s, const machine::Profile& profile);

}  // namespace bench
