// The features the personal-style benchmark compares a writer's lines with generated ones on: the
// union of today's five (style_measure.h: slant, width, extent, lifts, path) and the human-likeness
// features of bench/humanlike (curvature, sharp turns, stroke length, speed), as
// humanlike::line_features computes them (its first five are style_measure's, unchanged).
// Speed is NaN for ink without time stamps; a NaN is left out of a mean, a spread and a distance
// instead of spoiling it, so one source without time stamps costs that feature only.
#pragma once
#include <vector>

#include "ink/ink.h"
#include "line_features.h"

namespace style_bench {

constexpr size_t kUnionFeatures = humanlike::kFeatures;
constexpr size_t kTodaysFeatures = 5;  // the first five of the union
using Union = humanlike::Features;

// The mean over lines of each feature, NaNs left out (NaN when every line's is NaN).
Union mean_union(const std::vector<ink::Ink>& lines, double x_height_mm);
// The spread of the per-writer means: the standard deviation of each feature over the writers
// whose mean is a number (0 when fewer than two are).
Union union_spread(const std::vector<Union>& writer_means);
// The median of each feature over the writers (NaNs left out).
Union union_median(const std::vector<Union>& writer_means);
// The root mean square of (a - b) / spread over the first `features` features, leaving out those
// that are NaN on either side or have no spread; 0 when none is left.
double union_distance(const Union& a, const Union& b, const Union& spread,
                      size_t features = kUnionFeatures);

}  // namespace style_bench
