// Writes a synthetic training corpus (docs/corpus.md): DIR/train.jsonl, DIR/valid.jsonl and
// DIR/meta.json, lines of generated text in the hands of many synthetic writers across all fonts.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "corpus.h"
#include "synth/default_bias.h"

namespace synth::corpus {

struct CorpusOptions {
  std::string out_dir;
  size_t lines = 1000;
  uint64_t seed = 1;
  size_t writers = 200;
  double valid_fraction = 0.1;     // share of writers held out whole for validation
  std::string holdout_font;        // every writer of this font goes to validation only
  std::vector<std::string> fonts;  // empty: every shipped font
  double x_height_mm = 2.5;
  double bias = kDefaultBias;  // the font engine's usual variation
  double sample_rate_hz = 100;
  size_t min_chars = 12, max_chars = 60;  // the length of a line's text
  std::string words_path = "/usr/share/dict/american-english";
};

struct CorpusStats {
  Meta meta;
  size_t points = 0;
  double seconds = 0;
  double lines_per_second() const {
    return seconds > 0 ? static_cast<double>(meta.train_lines + meta.valid_lines) / seconds : 0;
  }
};

// Deterministic: the same options give byte-identical files. Throws CorpusError (or
// std::invalid_argument for bad options, e.g. an unknown font) before writing anything.
// `progress` (optional) is called every 1000 lines with the number done.
CorpusStats generate_corpus(const CorpusOptions& options,
                            const std::function<void(size_t)>& progress = nullptr);

// Which writers are held out: every writer of `holdout_font`, plus about `valid_fraction` of the
// rest (at least one when there are two writers or more), chosen by the seed.
std::vector<bool> validation_writers(const CorpusOptions& options,
                                     const std::vector<std::string>& writer_fonts);

}  // namespace synth::corpus
