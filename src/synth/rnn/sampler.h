// Sampling from the network with Eigen (a forward step is several times faster than libtorch at
// small batch; tests/sampler_test.cpp keeps the two equal). A batch of lines is one call, spread
// over threads; each line is computed on its own with its own random stream, so the same seed
// gives the same ink whatever the batch or the number of threads. (Matrix-vector products per
// line, not one matrix-matrix product over the batch: in this SSE2 build Eigen's GEMM is no faster
// per line, and a GEMM over one column rounds differently from one over several, so a line's ink
// would change with its batch-mates; docs/training.md has the measurements.)
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "synth/cancel.h"
#include "synth/default_bias.h"
#include "synth/rnn/dataset.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/network_shape.h"

namespace synth::rnn {

struct SampleOptions {
  double bias = kDefaultBias;  // Graves' sampling bias: sharper mixtures, smaller variances
  double temperature = 1.0;    // scales the sampling noise (after the bias)
  uint64_t seed = 1;
  // The runaway guard: a line that takes more than this many points per character, or whose
  // attention stays on one character this long, is sampled again with a higher bias.
  double max_points_per_char = 40;
  size_t max_points_on_one_char = 80;
  int max_retries = 3;
  double retry_bias_step = 0.75;
  int threads = 1;  // lines are shared out over this many threads, longest first
  // When the text ends in a letter or digit, the line's last stroke is dropped if at its first
  // point the attention past the end was already this share of that on the nearest character:
  // the network had begun a letter after the text. On the step-15353 network, 182 bench lines: 141
  // such strokes started at shares >= 1 (one point, drawn as a stray dot), the last letter's own
  // strokes at < 0.05 (37 lines), 4 between 0.05 and 1. Infinity keeps every stroke.
  double trailing_stroke_share = 0.1;
  // The writer's style vector, for a network with style inputs (ModelInfo::sizes.style numbers):
  // a fitted one (adapt's style method), a random writer (random_writer()), or empty: zero, the
  // average writer. A network without style inputs takes only the empty one.
  std::vector<float> style;
  // Looked at once per sampling step of every line (priming steps included): when it says stop,
  // sample() throws synth::Cancelled once every thread has seen it, within a step each.
  const CancelToken* cancel = nullptr;
};

// A plausible writer that never was: each dimension drawn from the normal distribution of the
// training writers' vectors (ModelInfo::style_mean, style_std), by `seed` alone. Throws
// std::invalid_argument for a network without style inputs or without that distribution.
std::vector<float> random_writer(const ModelInfo& info, uint64_t seed);

// The style vector a network with style inputs learnt for one of its training writers: the row of
// its writer_styles table for corpus writer `writer` (the header's style_writers). Throws
// std::invalid_argument for a network without style inputs or a writer it did not train on.
std::vector<float> training_writer(const ModelFile& model, int writer);

// Options::writer as a style vector: "random" (random_writer() by `seed`), a training writer's
// number (training_writer()), or "" for none (empty: the style's own or the average writer).
// Throws std::invalid_argument for anything else, naming what is accepted.
std::vector<float> writer_style(const ModelFile& model, const ModelInfo& info,
                                const std::string& writer, uint64_t seed);

// Handwriting to imitate (Graves 5.5): the network first reads these offsets (x-heights, as a
// Line) with their text, then writes the requested text in the same hand.
struct Priming {
  Line line;
};

struct SampledLine {
  std::vector<std::array<float, 3>> offsets;  // x-heights, not normalised; eos = pen lifts after
  bool runaway = false;  // still runaway after every retry (the last attempt is returned)
  int retries = 0;
  double bias = 0;  // the bias of the returned attempt
};

class Sampler {
 public:
  // Throws ModelError if the file does not hold a network or does not match its sizes.
  Sampler(const ModelFile& file, const std::string& path);
  ~Sampler();
  Sampler(Sampler&&) noexcept;
  Sampler& operator=(Sampler&&) noexcept;

  const ModelInfo& info() const;
  // Throws std::invalid_argument if a text has a character outside the alphabet.
  // `line_ids` (default 0, 1, ...) pick each line's random stream, so a line comes out the same
  // whichever batch it is sampled in.
  std::vector<SampledLine> sample(const std::vector<std::string>& texts,
                                  const SampleOptions& options, const Priming* priming = nullptr,
                                  std::vector<size_t> line_ids = {}) const;
  // Raw outputs with the pen moves fed in (teacher forcing), for the parity test with libtorch.
  std::vector<std::vector<float>> outputs(const Example& example,
                                          const std::vector<float>& style = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace synth::rnn
