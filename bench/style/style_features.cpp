#include "style_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace style_bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The numbers among the k-th features of `rows`.
std::vector<double> column(const std::vector<Union>& rows, size_t k) {
  std::vector<double> v;
  for (const Union& r : rows)
    if (std::isfinite(r[k])) v.push_back(r[k]);
  return v;
}

}  // namespace

Union mean_union(const std::vector<ink::Ink>& lines, double x_height_mm) {
  std::vector<Union> rows;
  for (const ink::Ink& l : lines) rows.push_back(humanlike::line_features(l, x_height_mm));
  Union m{};
  for (size_t k = 0; k < kUnionFeatures; ++k) {
    const std::vector<double> v = column(rows, k);
    double sum = 0;
    for (double x : v) sum += x;
    m[k] = v.empty() ? kNaN : sum / double(v.size());
  }
  return m;
}

Union union_spread(const std::vector<Union>& writer_means) {
  Union sd{};
  for (size_t k = 0; k < kUnionFeatures; ++k) {
    const std::vector<double> v = column(writer_means, k);
    if (v.size() < 2) continue;
    double mean = 0, sq = 0;
    for (double x : v) mean += x / double(v.size());
    for (double x : v) sq += (x - mean) * (x - mean);
    sd[k] = std::sqrt(sq / double(v.size() - 1));
  }
  return sd;
}

Union union_median(const std::vector<Union>& writer_means) {
  Union med{};
  for (size_t k = 0; k < kUnionFeatures; ++k) {
    std::vector<double> v = column(writer_means, k);
    if (v.empty()) {
      med[k] = kNaN;
      continue;
    }
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    med[k] = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  return med;
}

double union_distance(const Union& a, const Union& b, const Union& spread, size_t features) {
  double sq = 0;
  size_t used = 0;
  for (size_t k = 0; k < std::min(features, kUnionFeatures); ++k) {
    if (!std::isfinite(a[k]) || !std::isfinite(b[k]) || !(spread[k] > 0)) continue;
    const double z = (a[k] - b[k]) / spread[k];
    sq += z * z;
    ++used;
  }
  return used ? std::sqrt(sq / double(used)) : 0;
}

}  // namespace style_bench
