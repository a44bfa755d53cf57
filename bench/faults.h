// Streaming one fixed job to the virtual machine under injected faults (issue 10): the job without
// faults gives the reference trace; with a fault it must either draw the same strokes, each once
// and in order, or stop with a clear outcome. `penscript bench faults` reports, per fault kind and
// rate, the moves streamed, the resends, and the strokes lost, doubled or extra.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "link/streamer.h"
#include "machine/job.h"
#include "machine/profile.h"
#include "vm/faults.h"
#include "vm/virtual_machine.h"

namespace bench {

// The fixed page: `strokes` small joined loops in rows, like a few words of cursive.
ink::Ink fault_page(int strokes = 24);

struct FaultRun {
  bool connected = false;     // connected, and the job was streamed
  std::string connect_error;  // connect() failed or run() refused the job: it did not run
  link::StreamResult result;  // the job's, HOME first
  ink::Ink trace;             // what the pen drew
  vm::VmStats stats;          // bytes dropped, corrupted, duplicated; resets
  double job_time_s = 0;      // simulated
  // Simulated clock (the fault times') when the first move finished (homing is over) and when the
  // job ended: a fault "mid-job" is between the two.
  double first_move_done_s = -1, end_s = 0;
  double mid_job_s() const { return first_move_done_s + (end_s - first_move_done_s) / 2; }
};

// Connects to a new virtual machine with `faults` and streams `job` (HOME first).
FaultRun run_with_faults(const machine::Job& job, const machine::Profile& profile,
                         const vm::FaultSpec& faults, link::StreamOptions options = {});

struct FaultsBenchOptions {
  std::vector<double> rates = {0.001, 0.003, 0.01};
  int seeds = 1;  // runs per kind and rate, seeds 1..seeds
  int strokes = 6;
  double tolerance_mm = 0.05;
};
nlohmann::json run_faults_bench(const machine::Profile& profile, const FaultsBenchOptions& options);

}  // namespace bench
