// The q-th percentile as the corpus's line measures take it: the order statistic at
// floor(q * (n - 1)), not interpolated (ink::quantile interpolates), so that the corpus a seed
// makes stays the same byte for byte. 0 for no values.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace synth::corpus {

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1))];
}

}  // namespace synth::corpus
