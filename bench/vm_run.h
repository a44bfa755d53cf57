// Running a job on the virtual machine in this process, as `penscript write --vm` would, but on
// simulated time: the job's time is the simulated machine's, exact and independent of this
// computer's load.
#pragma once
#include <string>

#include "ink/ink.h"
#include "link/streamer.h"
#include "machine/job.h"
#include "machine/profile.h"
#include "vm/junction_meter.h"

namespace bench {

struct VmRunOptions {
  bool compensate_backlash = false;  // the firmware takes up the profile's backlash_mm
};

struct VmRun {
  double job_time_s = 0;  // simulated seconds from the first move sent to the last DONE
  ink::Ink trace;         // what the pen drew, page mm
  size_t underruns = 0;   // the streamer found the firmware's queue empty mid-job
  size_t max_in_flight = 0;
  size_t moves = 0;
  // The VM's smallest tip-to-paper gap during pen-up travel (mm): > 0 means no pen-up move dragged.
  double min_travel_clearance_mm = 0;
  vm::JunctionStats junctions;  // of the job (homing excluded), as the VM saw them executed
};

// Homes the machine, then streams `job` through link::Streamer over vm::InProcessTransport. Throws
// std::runtime_error when the machine refuses the job or raises an alarm.
VmRun run_on_vm(const machine::Job& job, const machine::Profile& profile,
                const VmRunOptions& options = {});

// The physical lower bound of a job: every move at the full rate of its slowest-to-finish axis
// (max over axes of steps / max_rate), with no acceleration and no stops: pen-down length plus
// pen-up travel at the maximum speed, plus the pen lifts and drops at full speed.
struct LowerBound {
  double total_s = 0;
  double draw_s = 0, travel_s = 0, z_s = 0;  // by move kind (Z: lifts and lowers)
};
LowerBound lower_bound(const machine::Job& job, const machine::Profile& profile);

}  // namespace bench
