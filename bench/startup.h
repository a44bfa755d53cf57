// Start-up cost of the penscript command (issue 22): wall time, CPU time and peak resident memory
// of the commands a person types most, each run several times as a child process (fork, exec,
// wait4's rusage), the median reported. Wall time includes waiting for a core on a busy machine;
// CPU time (user + system) does not. The target is under 50 ms and 30 MB for each: before the
// network's training moved to the penscript-torch helper, libtorch's 289 shared libraries cost
// every command about 1.4 s and 166 MB before main() (docs/benchmarks.md).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bench {

struct StartupCommand {
  std::string name;               // as reported, e.g. "write --dry-run"
  std::vector<std::string> args;  // after the program
  // Printed on standard output when the command is ready (the virtual machine's "serial: "): it
  // is timed to there and then stopped with SIGTERM. Empty: timed to its exit, which must be 0.
  std::string ready;
};

struct StartupOptions {
  std::string program;                   // the penscript to measure
  std::vector<StartupCommand> commands;  // empty: startup_commands(out_dir)
  int runs = 11;                         // per command, interleaved; the median is reported
  std::string out_dir;                   // for the files the commands write
  double target_ms = 50, target_mb = 30;
};

// --help, vm (until it serves its port), write --dry-run and synth, the last two on one short
// line with the stroke font (the network's start-up is loading its file: the same in both
// designs), and synth with the network as well, for comparison.
std::vector<StartupCommand> startup_commands(const std::string& out_dir);

// {"program", "runs", "commands": [{"name", "args", "median_ms", "min_ms", "max_ms",
// "median_cpu_ms", "median_max_rss_mb", "within_target"}], "target_ms", "target_mb"}; the target
// is on the median wall time and memory. Throws std::runtime_error
// when a command fails or never becomes ready.
nlohmann::json run_startup(const StartupOptions& options);

}  // namespace bench
