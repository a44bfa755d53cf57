// The sampler's speed: one line on one thread and a page on several, each the best of some runs.
// CPU time is reported beside wall time because on a busy machine wall time mostly measures the
// other processes. To compare with an older sampler, bench/rnn/run.sh --baseline-commit SHA builds
// that commit's rnn_bench and runs the two in turn, so a burst of load hits both.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "synth/rnn/sampler.h"

namespace rnn_bench {

struct Timing {
  double wall_s = 1e9, cpu_s = 1e9;  // best of the runs
  size_t chars = 0, points = 0;
};

struct SpeedReport {
  Timing line;  // one 75-character line, one thread
  Timing page;  // 30 lines on `threads` threads
  int threads = 2;
};

SpeedReport measure_speed(const synth::rnn::Sampler& sampler, const std::vector<std::string>& page,
                          const std::string& line, const synth::rnn::Priming* priming, int threads,
                          int runs);

// The table, in Markdown, and one line for scripts: "speed cpu_ms_per_char line=<x> page=<y>".
void print_speed(std::ostream& out, const SpeedReport& report);

}  // namespace rnn_bench
