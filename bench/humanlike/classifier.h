// A two-sample test by classification: if a classifier trained on some lines' features cannot tell
// which source held-out lines came from better than chance, the sources look alike in those
// features. The classifier is the simplest well-understood one, logistic regression on
// standardised features with a small ridge penalty (so separable data still has an answer), fitted
// by Newton's method. Cross-validation folds are whole groups (a writer, with the generated lines
// of that writer's texts), so no writer and no text is on both sides of a split.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace humanlike {

struct Sample {
  std::vector<double> x;  // features
  int label = 0;          // 0 or 1
  int group = 0;          // the fold unit
};

// Weights (the intercept last) of a logistic regression on `samples` with their features already
// standardised; `ridge` penalises the weights, not the intercept.
std::vector<double> fit_logistic(const std::vector<Sample>& samples, double ridge = 1e-2);
double predict(const std::vector<double>& weights, const std::vector<double>& x);  // P(label 1)

// Balanced accuracy (the mean of the two classes' recalls: 0.5 is chance whatever the class
// sizes) of the held-out predictions over `folds` folds of whole groups, the groups dealt out to
// folds in an order shuffled with `seed`. Each fold's training part alone sets the
// standardisation. Needs at least two groups.
double cross_validated_accuracy(const std::vector<Sample>& samples, size_t folds, uint64_t seed);

}  // namespace humanlike
