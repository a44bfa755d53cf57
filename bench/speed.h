// Speed: the paper's maximum speed (a long straight move, measured from the virtual machine's
// trace), and the time to write a fixed A5 page with the look-ahead planner against the paper's
// stop-and-go at the same maximum rate and acceleration, against the physical lower bound.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "ink/ink.h"
#include "machine/profile.h"
#include "shaping.h"
#include "synth/engine.h"

namespace bench {

struct SpeedOptions {
  std::string engine = "font";
  synth::Options synth;
  bool tiny = false;  // one short line instead of the A5 page (the smoke test)
  Shaping shaping;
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
  ink::Ink trace;
};
PageTiming time_page(const ink::Ink& page, const machine::Profile& profile);

}  // namespace bench
