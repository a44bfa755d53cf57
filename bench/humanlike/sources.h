// The sources compared with people: each network model file (the rnn engine) and the font engine,
// with what the bench needs of each beyond the Engine interface: the network's Sampler, to count
// runaway lines (the engine does not report them).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "synth/engine.h"
#include "synth/rnn/sampler.h"

namespace humanlike {

struct Source {
  std::string name;                              // "font", or the model's label
  std::string model;                             // the model file; "" for the font engine
  std::unique_ptr<synth::Engine> engine;         // one thread: the timings are per thread
  std::unique_ptr<synth::rnn::Sampler> sampler;  // networks only
  std::string style;                             // the style file or name it writes in
  synth::rnn::Priming priming;                   // the style the engine primes with
  int step = 0;                                  // training step from the model's header
  double valid_nats = 0;
};

// "LABEL=PATH" or "PATH" (labelled by its position: "model1", ...).
Source network_source(const std::string& spec, size_t index, const std::string& style);
Source font_source();

// The share of `texts` still runaway after the sampler's retries, sampled as the engine samples
// them (the same seed and line numbers), and the share retried at all.
struct Runaway {
  size_t lines = 0, retried = 0, runaway = 0;
};
Runaway count_runaway(const Source& source, const std::vector<std::string>& texts, double bias,
                      uint64_t seed);

}  // namespace humanlike
