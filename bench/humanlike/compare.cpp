#include "compare.h"

#include <algorithm>
#include <cmath>

#include "classifier.h"
#include "synth/font/rng.h"

namespace humanlike {
namespace {

double at(const std::vector<double>& sorted, double q) {
  const double pos = q * double(sorted.size() - 1);
  const size_t lo = size_t(std::floor(pos)), hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - double(lo));
}

// The features finite in every line of every set.
std::vector<size_t> shared_features(const std::vector<const std::vector<Features>*>& sets) {
  std::vector<size_t> keep;
  for (size_t k = 0; k < kFeatures; ++k) {
    bool all = true;
    for (const auto* set : sets)
      for (const Features& f : *set) all = all && std::isfinite(f[k]);
    if (all) keep.push_back(k);
  }
  return keep;
}

Sample sample(const Features& f, const std::vector<size_t>& keep, int label, int group) {
  Sample s;
  for (size_t k : keep) s.x.push_back(f[k]);
  s.label = label;
  s.group = group;
  return s;
}

std::vector<std::string> names(const std::vector<size_t>& keep) {
  std::vector<std::string> out;
  for (size_t k : keep) out.push_back(kFeatureNames[k]);
  return out;
}

}  // namespace

Quartiles quartiles(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  Quartiles q;
  q.n = values.size();
  if (values.empty()) return {NAN, NAN, NAN, 0};
  std::sort(values.begin(), values.end());
  q.q1 = at(values, 0.25);
  q.median = at(values, 0.5);
  q.q3 = at(values, 0.75);
  return q;
}

std::array<Quartiles, kFeatures> feature_quartiles(const std::vector<Features>& lines) {
  std::array<Quartiles, kFeatures> out;
  for (size_t k = 0; k < kFeatures; ++k) {
    std::vector<double> v;
    for (const Features& f : lines) v.push_back(f[k]);
    out[k] = quartiles(v);
  }
  return out;
}

Separation tell_apart(const std::vector<Features>& people, const std::vector<Features>& source,
                      const std::vector<int>& groups, size_t folds, uint64_t seed) {
  const std::vector<size_t> keep = shared_features({&people, &source});
  std::vector<Sample> samples;
  for (size_t i = 0; i < people.size(); ++i)
    samples.push_back(sample(people[i], keep, 0, groups[i]));
  for (size_t i = 0; i < source.size(); ++i)
    samples.push_back(sample(source[i], keep, 1, groups[i]));
  Separation s;
  s.accuracy = s.low = s.high = cross_validated_accuracy(samples, folds, seed);
  s.features = names(keep);
  return s;
}

Separation halves(const std::vector<Features>& people, const std::vector<int>& writers,
                  size_t splits, size_t folds, uint64_t seed, bool by_writer) {
  std::vector<int> ids = writers;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  const std::vector<size_t> keep = shared_features({&people});
  synth::font::Rng rng(seed);
  Separation s;
  s.features = names(keep);
  s.low = 1;
  s.high = 0;
  double sum = 0;
  for (size_t r = 0; r < splits; ++r) {
    for (size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[rng.index(i)]);
    const std::vector<int> first(ids.begin(), ids.begin() + std::ptrdiff_t(ids.size() / 2));
    std::vector<Sample> samples;
    for (size_t i = 0; i < people.size(); ++i) {
      const bool a = std::find(first.begin(), first.end(), writers[i]) != first.end();
      samples.push_back(sample(people[i], keep, a ? 0 : 1, by_writer ? writers[i] : int(i)));
    }
    const double acc = cross_validated_accuracy(samples, folds, seed + r + 1);
    sum += acc;
    s.low = std::min(s.low, acc);
    s.high = std::max(s.high, acc);
  }
  s.accuracy = splits ? sum / double(splits) : 0.5;
  return s;
}

}  // namespace humanlike
