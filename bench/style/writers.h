// The benchmark's writers: their lines from one file of the corpus, only those the network can
// write as it was trained (its alphabet, at most 40 characters and 700 points).
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/corpus/corpus.h"
#include "synth/rnn/model_file.h"

namespace style_bench {

struct Writer {
  int id = -1;
  std::vector<synth::corpus::Record> lines;
};

// The writers `ids` (every writer when empty) of `file` (e.g. DIR/valid.jsonl), up to
// `per_writer` usable lines each, in the file's order.
std::map<int, Writer> read_writers(const std::string& file, const std::set<int>& ids,
                                   const synth::rnn::ModelFile& model, size_t per_writer);

// The records as ink with time stamps at `rate_hz` points per second (the corpus's rate: records
// keep none, and the speed feature needs them).
std::vector<ink::Ink> inks(const std::vector<synth::corpus::Record>& records, double rate_hz);

}  // namespace style_bench
