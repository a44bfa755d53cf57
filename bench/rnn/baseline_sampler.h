// The sampler as it was before the per-line rewrite (commit 536004f), kept only so rnn_bench can
// time the current sampler against it in the same run (on a shared machine only ratios measured
// side by side mean anything). Not used by penscript.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "synth/rnn/sampler.h"

namespace rnn_bench {

using synth::rnn::Example;
using synth::rnn::ModelFile;
using synth::rnn::ModelInfo;
using synth::rnn::Priming;
using synth::rnn::SampledLine;
using synth::rnn::SampleOptions;

class BaselineSampler {
 public:
  // Throws ModelError if the file does not hold a network or does not match its sizes.
  BaselineSampler(const ModelFile& file, const std::string& path);
  ~BaselineSampler();
  BaselineSampler(BaselineSampler&&) noexcept;
  BaselineSampler& operator=(BaselineSampler&&) noexcept;

  const ModelInfo& info() const;
  // Throws std::invalid_argument if a text has a character outside the alphabet.
  // `line_ids` (default 0, 1, ...) pick each line's random stream, so a line comes out the same
  // whichever batch it is sampled in.
  std::vector<SampledLine> sample(const std::vector<std::string>& texts,
                                  const SampleOptions& options, const Priming* priming = nullptr,
                                  std::vector<size_t> line_ids = {}) const;
  // Raw outputs with the pen moves fed in (teacher forcing), for the parity test with libtorch.
  std::vector<std::vector<float>> outputs(const Example& example) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rnn_bench
