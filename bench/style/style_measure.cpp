#include "style_measure.h"

#include <algorithm>
#include <cmath>

namespace style_bench {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const size_t lo = size_t(std::floor(at)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

}  // namespace

Features line_features(const ink::Ink& line, double x_height_mm) {
  Features f{};
  const double xh = x_height_mm;
  double lean_sum = 0, lean_weight = 0;
  std::vector<double> ys;
  for (const ink::Stroke& s : line.strokes)
    for (size_t i = 0; i < s.size(); ++i) {
      ys.push_back(s[i].y);
      if (i == 0) continue;
      const double dx = s[i].x - s[i - 1].x, dy = s[i].y - s[i - 1].y;
      const double len = std::hypot(dx, dy);
      // Near-vertical segments only (within 45 degrees): the down- and up-strokes of letters.
      if (len <= 0 || std::abs(dx) >= std::abs(dy)) continue;
      lean_sum += std::atan(dx / -dy) * len;  // dx/(-dy): the same for up- and down-strokes
      lean_weight += len;
    }
  f[0] = lean_weight > 0 ? lean_sum / lean_weight * 180 / M_PI : 0;
  const size_t chars = std::max<size_t>(line.text.size(), 1);
  const size_t written = std::max<size_t>(
      size_t(std::count_if(line.text.begin(), line.text.end(), [](char c) { return c != ' '; })),
      1);
  f[1] = ink::bounds(line).width() / xh / double(chars);
  f[2] = (percentile(ys, 0.95) - percentile(ys, 0.05)) / xh;
  f[3] = double(line.strokes.size()) / double(written);
  f[4] = ink::pen_down_length(line) / xh / double(written);
  return f;
}

Features mean_features(const std::vector<ink::Ink>& lines, double x_height_mm) {
  Features m{};
  for (const ink::Ink& l : lines) {
    const Features f = line_features(l, x_height_mm);
    for (size_t k = 0; k < kFeatures; ++k) m[k] += f[k] / double(lines.size());
  }
  return m;
}

Features writer_spread(const std::vector<Features>& writer_means) {
  Features mean{}, sd{};
  const double n = double(writer_means.size());
  for (const Features& f : writer_means)
    for (size_t k = 0; k < kFeatures; ++k) mean[k] += f[k] / n;
  for (const Features& f : writer_means)
    for (size_t k = 0; k < kFeatures; ++k) sd[k] += (f[k] - mean[k]) * (f[k] - mean[k]);
  for (size_t k = 0; k < kFeatures; ++k) sd[k] = std::sqrt(sd[k] / std::max(n - 1, 1.0));
  return sd;
}

double style_distance(const Features& a, const Features& b, const Features& spread) {
  double sq = 0;
  for (size_t k = 0; k < kFeatures; ++k) {
    const double z = spread[k] > 0 ? (a[k] - b[k]) / spread[k] : 0;
    sq += z * z;
  }
  return std::sqrt(sq / double(kFeatures));
}

}  // namespace style_bench
