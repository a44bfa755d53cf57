#include "sources.h"

#include "synth/rnn/model_file.h"
#include "synth/rnn/resampling.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/style.h"

namespace humanlike {

Source network_source(const std::string& spec, size_t index, const std::string& style) {
  Source s;
  const size_t eq = spec.find('=');
  s.name = eq == std::string::npos ? "model" + std::to_string(index + 1) : spec.substr(0, eq);
  s.model = eq == std::string::npos ? spec : spec.substr(eq + 1);
  const synth::rnn::ModelFile file = synth::rnn::load_model_file(s.model);
  const auto training = file.header.value("training", nlohmann::json::object());
  s.step = training.value("steps", 0);
  s.valid_nats = training.value("valid_nats_per_point", 0.0);
  s.engine = synth::rnn::make_rnn_engine(s.model, 1);
  s.sampler = std::make_unique<synth::rnn::Sampler>(file, s.model);
  // Without --style each network writes in its own default (the style beside its file), as
  // `penscript write` would.
  s.style = style.empty() ? synth::rnn::default_style_path(s.model) : style;
  s.priming =
      synth::rnn::load_style(s.style, s.sampler->info(), synth::rnn::model_resampling(file));
  return s;
}

Source font_source() {
  Source s;
  s.name = "font";
  s.engine = synth::make_engine("font");
  return s;
}

Runaway count_runaway(const Source& source, const std::vector<std::string>& texts, double bias,
                      uint64_t seed) {
  Runaway r;
  if (!source.sampler) return r;
  synth::rnn::SampleOptions so;
  so.bias = bias;
  so.seed = seed;
  const synth::rnn::Priming* prime =
      source.priming.line.offsets.empty() ? nullptr : &source.priming;
  for (const auto& line : source.sampler->sample(texts, so, prime)) {
    ++r.lines;
    r.retried += line.retries > 0;
    r.runaway += line.runaway;
  }
  return r;
}

}  // namespace humanlike
