// `penscript corpus --unipen DIR`: a UNIPEN release (DIR/data/<category>/<site>/...*.dat and
// DIR/include/...) to the training corpus, split by writer into train, valid and test, with a
// report of what each site gave and what the cleaning dropped and why (docs/corpus.md).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "synth/corpus/corpus.h"
#include "synth/corpus/unipen_lines.h"

namespace synth::corpus::unipen {

struct CorpusOptions {
  std::string root;     // the release: holds data/ and include/
  std::string out_dir;  // train.jsonl, valid.jsonl, test.jsonl, meta.json, cleaning.json
  LineOptions line;
  uint64_t seed = 1;               // which writers are held out
  double valid_fraction = 0.06;    // writers for validation (the training's tuning set)
  double test_fraction = 0.06;     // writers for evaluation only
  std::string sheet_dir;           // contact sheets (SVG per site) here, if not empty
  std::vector<std::string> sites;  // only these sites (default: all)
};

struct SiteReport {
  std::string site;
  size_t files = 0, broken_files = 0, segments = 0;
  std::array<size_t, kDropReasons> lines{};  // by Drop, Drop::Kept first
  size_t writers = 0;
  bool y_up = false;
  std::array<size_t, 3> files_by_numbering{};  // how many files read each Numbering best
  size_t kept() const { return lines[0]; }
};

struct CorpusReport {
  std::vector<SiteReport> sites;
  std::vector<std::string> errors;  // broken files, "<file>:<line>: what"
  Meta meta;
  size_t points = 0;
  std::string json() const;   // cleaning.json
  std::string table() const;  // one row per site, for the terminal
};

// Throws CorpusError when DIR is not a UNIPEN release or the output cannot be written. A broken
// segment file is skipped and named in the report's errors; everything else is kept.
CorpusReport build_corpus(const CorpusOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

// Which of train (0), valid (1), test (2) a writer goes to: a function of the seed and the
// writer's name only, so adding a site moves no other writer.
int writer_split(const std::string& writer, uint64_t seed, double valid_fraction,
                 double test_fraction);

}  // namespace synth::corpus::unipen
