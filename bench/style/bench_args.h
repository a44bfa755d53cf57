// style_bench's command line (style_bench.cpp's header comment lists it).
#pragma once
#include <string>
#include <vector>

#include "synth/rnn/adapt.h"

namespace style_bench {

struct BenchArgs {
  std::string model;     // the network measured; "" = the shipped one
  std::string baseline;  // a second network (e.g. one without style inputs) compared; "" = none
  std::string corpus;    // required: a `penscript corpus` folder with meta.json
  std::string split = "valid";  // valid: the tuning writers; test: the evaluation writers
  std::string out = "/tmp/style-bench", figure;
  // The reference: each writer's last `eval` usable lines, whatever --sizes says, so that runs of
  // different sizes measure against the same lines; the samples are the first lines.
  size_t writers = 3, eval = 8;
  std::vector<size_t> sizes = {5, 10, 20};
  // These writers (of the split's candidates) instead of --writers' choice by kind: to run one
  // writer per process side by side, each measuring what one run would.
  std::vector<size_t> only;
  int threads = 1;  // the wall time is on one core
  bool ocr = true;
  bool post_train = true;
  synth::rnn::AdaptOptions tuning;  // post-training (defaults: penscript adapt's)
  // The style-vector fit (--train style): penscript adapt's defaults for it.
  int style_steps = synth::rnn::kStyleFitSteps;
  double style_lr = synth::rnn::kStyleFitLearningRate;
  int style_patience = -1;  // -1: the post-training's
  // An L2 prior on the fitted vector (AdaptOptions::l2_sp toward its start, zero: the average
  // writer): 0, as penscript adapt; training held its writers' vectors to 0.01 x |s|^2
  // (--style-l2).
  double style_l2 = 0;
};

// Throws std::invalid_argument (with the usage) for an unknown or incomplete option.
BenchArgs parse_args(int argc, char** argv);

}  // namespace style_bench
