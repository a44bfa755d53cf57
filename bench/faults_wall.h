// The faults benchmark on the wall clock (issue 23): the in-process VM of bench/faults.h pays no
// timeout in real time, a serial line does. This streams the same kind of job to the VM served on
// a real pseudo-terminal (vm::PtyServer, as `penscript write --vm`), through link::SerialPort, and
// measures wall time and machine time (the VM's clock, which runs on while the host waits) under
// byte faults against the fault-free run at the same speed, side by side in one run.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "ink/ink.h"
#include "link/streamer.h"
#include "machine/profile.h"
#include "vm/faults.h"

namespace bench {

struct WallRun {
  bool connected = false;
  std::string error;  // connect() failed, or the job did not run
  link::StreamResult result;
  ink::Ink trace;
  double wall_s = 0, machine_s = 0;  // from the first byte of the job to its end
  bool capped = false;               // stopped at max_wall_s (the figure is a lower bound)
  uint64_t bytes_faulted = 0;
};

// Serves a fresh VM with `faults` at `speed` times real time and streams `job` (HOME first),
// cancelling it after `max_wall_s` of wall time.
WallRun run_on_pty(const machine::Job& job, const machine::Profile& profile,
                   const vm::FaultSpec& faults, double speed, double max_wall_s);

struct WallBenchOptions {
  std::vector<double> rates = {0.001, 0.01};  // of each fault: drop, corrupt and dup together
  int seeds = 3;                              // rounds; each runs fault-free and every rate once
  int strokes = 18;
  double speed = 200;
  double max_wall_s = 120;  // per job: the old streamer took hours at 1 %
  double tolerance_mm = 0.05;
};
nlohmann::json run_faults_wall_bench(const machine::Profile& profile,
                                     const WallBenchOptions& options);

}  // namespace bench
