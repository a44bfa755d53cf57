// The benchmark's rows and totals: each condition's lines for a writer measured against the
// writer's reference lines (style distance over the feature union and over today's five, in
// units of the writers' spread; Tesseract CER through bench/legibility's one OCR pipeline), one
// markdown row printed per measurement and the means per condition at the end.
#pragma once
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "style_features.h"

namespace style_bench {

constexpr double kXh = 2.5;  // the corpus's x-height, and the one the lines are generated at

// An adaptation's wall time, and its CPU time: on one thread, what the wall time would be on an
// idle core (the benchmark shares its cores with training runs). Negative: no adaptation.
struct Timing {
  double wall = -1, cpu = -1;
};

struct Measured {
  double distance = 0, distance5 = 0;  // the union's, today's five
  size_t edits = 0, chars = 0;         // Tesseract's, 0 and 0 without OCR
};

class Results {
 public:
  Results(const Union& spread, bool ocr, std::string out_dir, std::ostream& out);
  void print_header() const;
  // Measures `lines` against `reference`, prints the row and adds it to `condition` at `n` lines
  // (0: no samples used).
  Measured add(int writer, const std::string& condition, size_t n,
               const std::vector<ink::Ink>& lines, const Union& reference, Timing adapt,
               const std::string& note);
  // The floor and the ceiling: the writer's other lines (`pool`) against the reference for the
  // distance, and Tesseract's CER on the reference lines themselves (the texts every condition
  // writes).
  void add_own(int writer, const std::vector<ink::Ink>& pool, const std::vector<ink::Ink>& eval,
               const Union& reference);
  // Counts the writer's measurements without samples (pretrained, own lines) at `n` lines too,
  // so that each size's means compare the conditions over the same writers.
  void also_at(int writer, size_t n);
  // The means per condition and number of lines, over the writers measured.
  void print_summary() const;

 private:
  Measured ocr(int writer, const std::string& condition, size_t n,
               const std::vector<ink::Ink>& lines) const;
  void record(int writer, const std::string& condition, size_t n, const Measured& m, Timing adapt,
              const std::string& note, bool print = true);
  struct Cell {
    double distance = 0, distance5 = 0, wall = 0, cpu = 0;
    size_t edits = 0, chars = 0, n = 0, adapted = 0;
  };
  Union spread_;
  bool ocr_;
  std::string dir_;
  std::ostream& out_;
  std::map<std::pair<size_t, std::string>, Cell> cells_;       // by lines, then condition
  std::vector<std::string> order_;                             // conditions in first-seen order
  std::map<std::pair<int, std::string>, Measured> unsampled_;  // by writer, condition: n = 0
};

}  // namespace style_bench
