// What kind of hand a writer has, from the mean features of their reference lines
// (style_features.h), so that the benchmark measures different hands instead of the first few:
//   print or cursive   pen lifts per written character: printed letters take one or more strokes
//                      each, joined (cursive) writing lifts the pen for words, dots and crossings;
//   upright or slanted the lean of the down-strokes, degrees;
//   small or large     extent and width per character (x-heights) against the population's
//                      median: the sum of the two, each in units of the writers' spread.
#pragma once
#include <string>
#include <vector>

#include "style_features.h"

namespace style_bench {

constexpr double kCursiveLifts = 0.6;  // fewer lifts per character than this: cursive
constexpr double kSlantedDeg = 10;     // a lean of more than this either way: slanted

struct WriterKind {
  bool cursive = false, slanted = false, large = false;
  std::string name() const;  // e.g. "cursive, slanted, small"
  bool operator==(const WriterKind& o) const {
    return cursive == o.cursive && slanted == o.slanted && large == o.large;
  }
};

// The kind of a writer whose reference lines have the mean `ref`; `median` and `spread` are the
// population's (union_median, union_spread).
WriterKind writer_kind(const Union& ref, const Union& median, const Union& spread);

struct Candidate {
  int id = -1;
  WriterKind kind;
  size_t lines = 0;  // usable lines: more lets more sample sizes be measured
};

// Up to `n` of the candidates (their indices, in the order chosen), each time the one that adds
// the most of the six kinds (print, cursive, upright, slanted, small, large) not yet chosen, then
// a combination of kinds not yet chosen, then the most lines, then the lowest id.
std::vector<size_t> choose_writers(const std::vector<Candidate>& candidates, size_t n);

}  // namespace style_bench
