#include "writer_kind.h"

#include <array>
#include <cmath>
#include <tuple>

namespace style_bench {
namespace {

enum : size_t { kSlant = 0, kWidth = 1, kExtent = 2, kLifts = 3 };

double z(const Union& v, const Union& median, const Union& spread, size_t k) {
  return spread[k] > 0 && std::isfinite(v[k]) && std::isfinite(median[k])
             ? (v[k] - median[k]) / spread[k]
             : 0;
}

// The three kinds a writer adds, as indices into the six: print 0 / cursive 1, upright 2 /
// slanted 3, small 4 / large 5.
std::array<size_t, 3> kinds(const WriterKind& k) {
  return {k.cursive ? 1u : 0u, k.slanted ? 3u : 2u, k.large ? 5u : 4u};
}

}  // namespace

std::string WriterKind::name() const {
  return std::string(cursive ? "cursive" : "print") + ", " + (slanted ? "slanted" : "upright") +
         ", " + (large ? "large" : "small");
}

WriterKind writer_kind(const Union& ref, const Union& median, const Union& spread) {
  WriterKind k;
  k.cursive = ref[kLifts] < kCursiveLifts;
  k.slanted = std::abs(ref[kSlant]) > kSlantedDeg;
  k.large = z(ref, median, spread, kExtent) + z(ref, median, spread, kWidth) > 0;
  return k;
}

std::vector<size_t> choose_writers(const std::vector<Candidate>& candidates, size_t n) {
  std::vector<size_t> chosen;
  std::array<bool, 6> covered{};
  std::vector<WriterKind> combinations;
  std::vector<bool> taken(candidates.size(), false);
  while (chosen.size() < n) {
    size_t best = candidates.size();
    std::tuple<int, int, size_t, int> best_score{-1, -1, 0, 0};
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (taken[i]) continue;
      const Candidate& c = candidates[i];
      int fresh = 0;
      for (size_t k : kinds(c.kind)) fresh += !covered[k];
      bool new_combination = true;
      for (const WriterKind& w : combinations) new_combination &= !(w == c.kind);
      const std::tuple<int, int, size_t, int> score{fresh, new_combination, c.lines, -c.id};
      if (best == candidates.size() || score > best_score) best = i, best_score = score;
    }
    if (best == candidates.size()) break;
    taken[best] = true;
    chosen.push_back(best);
    for (size_t k : kinds(candidates[best].kind)) covered[k] = true;
    combinations.push_back(candidates[best].kind);
  }
  return chosen;
}

}  // namespace style_bench
