#include "writers.h"

#include "line_features.h"
#include "synth/rnn/dataset.h"
#include "synth/rnn/network_shape.h"
#include "synth/rnn/resampling.h"

namespace style_bench {

std::map<int, Writer> read_writers(const std::string& file, const std::set<int>& ids,
                                   const synth::rnn::ModelFile& model, size_t per_writer) {
  const synth::rnn::ModelInfo info = synth::rnn::info_from_json(model.header, "model");
  synth::rnn::PrepareOptions prep;
  // The corpus's points are as the network was trained on them: in time (keep them all), or to
  // be resampled in space.
  const synth::rnn::Resampling resampling = synth::rnn::model_resampling(model);
  prep.spacing = resampling.points_per_second > 0 ? 0 : resampling.spacing;
  prep.x_height_mm = 2.5;
  prep.max_chars = 40;
  prep.max_points = 700;
  std::map<int, Writer> writers;
  synth::corpus::CorpusReader reader(file);
  synth::corpus::Record r;
  while (reader.next(r)) {
    if (!ids.empty() && !ids.count(r.writer)) continue;
    Writer& w = writers[r.writer];
    w.id = r.writer;
    if (w.lines.size() >= per_writer) continue;
    if (!synth::rnn::unknown_characters(info.alphabet, r.text).empty()) continue;
    if (!synth::rnn::usable(synth::rnn::prepare_line(r.text, r.points, prep), prep)) continue;
    w.lines.push_back(r);
  }
  return writers;
}

std::vector<ink::Ink> inks(const std::vector<synth::corpus::Record>& records, double rate_hz) {
  std::vector<ink::Ink> out;
  for (const auto& r : records) {
    out.push_back(synth::corpus::ink_from_record(r));
    humanlike::stamp_times(out.back(), rate_hz);
  }
  return out;
}

}  // namespace style_bench
