// Comparing a source's lines with people's: each feature's quartiles, and the classifier test
// (classifier.h) on the features every line of both sets has (speed needs time stamps).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "line_features.h"

namespace humanlike {

struct Quartiles {
  double q1 = 0, median = 0, q3 = 0;
  size_t n = 0;  // lines with the feature (NaN left out)
};
Quartiles quartiles(std::vector<double> values);
std::array<Quartiles, kFeatures> feature_quartiles(const std::vector<Features>& lines);

struct Separation {
  double accuracy = 0.5;              // balanced, cross-validated; 0.5 = indistinguishable
  double low = 0.5, high = 0.5;       // the range over repetitions (the halves baseline)
  std::vector<std::string> features;  // the features the classifier used
};

// How often a classifier tells `source` lines from `people` lines; groups[i] is the writer of
// people[i] and of the source's line of the same text (source[i]).
Separation tell_apart(const std::vector<Features>& people, const std::vector<Features>& source,
                      const std::vector<int>& groups, size_t folds, uint64_t seed);

// The baseline: the test writers split into two random halves, `splits` times, and one half's
// lines told from the other's; the mean accuracy and its range. With `by_writer` the folds are
// whole writers, as in tell_apart(), so only what sets the halves apart as groups counts (chance
// is 0.5); without it the folds are single lines and a writer's other lines are in training: how
// well the features recognise a writer.
Separation halves(const std::vector<Features>& people, const std::vector<int>& writers,
                  size_t splits, size_t folds, uint64_t seed, bool by_writer = true);

}  // namespace humanlike
