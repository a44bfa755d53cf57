// One writer's part of the benchmark: the conditions (style_bench.cpp's header lists them) at each
// sample size the writer has lines for, measured against the writer's reference lines.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "bench_args.h"
#include "results.h"
#include "synth/engine.h"
#include "synth/rnn/model_file.h"
#include "writers.h"

namespace style_bench {

struct BenchContext {
  const BenchArgs& args;
  const synth::rnn::ModelFile& model;  // the network measured (args.model)
  double rate_hz;                      // the corpus's points per second
  Results results;
  std::unique_ptr<synth::Engine> engine, baseline;  // baseline: null without --baseline
};

// A writer's own line and the same text by each condition, one above the other.
struct Figure {
  std::vector<ink::Ink> rows;
  std::string caption;
};

// Measures `writer` (its last args.eval lines the reference, samples from the lines before) and
// fills `figure` (when empty) from the first writer at 10 lines (else its largest size).
void bench_writer(BenchContext& ctx, const Writer& writer, Figure& figure);

void save_figure(const Figure& figure, const std::string& path);

}  // namespace style_bench
