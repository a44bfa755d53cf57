#include "synth/rnn/corpus_lines.h"

#include <fstream>
#include <stdexcept>

#include "synth/corpus/corpus.h"

namespace synth::rnn {
namespace {

std::vector<Line> read_file(const std::string& path, const PrepareOptions& options, size_t limit,
                            size_t& skipped) {
  std::vector<Line> lines;
  corpus::CorpusReader reader(path);
  corpus::Record record;
  while ((limit == 0 || lines.size() < limit) && reader.next(record)) {
    Line line = prepare_line(record.text, record.points, options);
    line.writer = record.writer;
    if (usable(line, options))
      lines.push_back(std::move(line));
    else
      ++skipped;
  }
  return lines;
}

}  // namespace

CorpusLines read_corpus_lines(const std::string& dir, PrepareOptions options,
                              size_t max_train_lines, size_t max_valid_lines) {
  CorpusLines out;
  const std::string meta_path = dir + "/meta.json";
  if (std::ifstream(meta_path)) {
    corpus::Meta meta = corpus::read_meta(meta_path);
    if (meta.x_height_mm > 0) options.x_height_mm = meta.x_height_mm;
    out.record = nlohmann::json::parse(corpus::meta_to_json(meta));
  }
  out.x_height_mm = options.x_height_mm;
  out.train = read_file(dir + "/train.jsonl", options, max_train_lines, out.skipped);
  out.valid = read_file(dir + "/valid.jsonl", options, max_valid_lines, out.skipped);
  if (out.train.empty()) throw std::runtime_error(dir + "/train.jsonl has no usable lines");
  out.record["dir"] = dir;
  out.record["used_train_lines"] = out.train.size();
  out.record["used_valid_lines"] = out.valid.size();
  out.record["spacing_x_heights"] = options.spacing;
  out.record["max_points"] = options.max_points;
  return out;
}

}  // namespace synth::rnn
