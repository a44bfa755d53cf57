// The sampler's speed, timed against the previous sampler (baseline_sampler.h) in the same run,
// interleaved, so a burst of load on this shared machine hits both: the ratio is the figure to
// trust, the absolute times are this machine at this moment. CPU time is reported beside wall
// time because on a busy machine wall time mostly measures the other processes.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "baseline_sampler.h"
#include "synth/rnn/sampler.h"

namespace rnn_bench {

struct Timing {
  double wall_s = 1e9, cpu_s = 1e9;  // best of the runs
  size_t chars = 0, points = 0;
};

struct SpeedReport {
  Timing line, line_baseline;  // one 75-character line, one thread
  Timing page, page_baseline;  // 30 lines on `threads` threads
  int threads = 2;
  double max_output_difference = 0;  // |current - previous| over a teacher-forced line
};

SpeedReport measure_speed(const synth::rnn::Sampler& current, const BaselineSampler& previous,
                          const std::vector<std::string>& page, const std::string& line,
                          const Priming* priming, int threads, int runs);

// The table, in Markdown.
void print_speed(std::ostream& out, const SpeedReport& report);

}  // namespace rnn_bench
