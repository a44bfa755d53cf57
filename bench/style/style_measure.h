// A writer's style as a few numbers one can see on the page, measured on lines of ink (mm, y down,
// baseline at y = 0), so a generated line can be compared with a writer's own lines:
//   slant      the lean of the near-vertical pen-down strokes, degrees (positive leans right);
//   width      ink width per character (spaces included), x-heights: letter width and spacing;
//   extent     the height of the ink's central 90 % (5th to 95th percentile of y), x-heights:
//              ascenders and descenders against the x band;
//   lifts      pen lifts per written character: joined (cursive) or printed letters;
//   path       pen-down length per written character, x-heights: how much each letter draws
//              (loops, flourishes, overwriting).
// The distance between two sets of lines compares their mean features, each in units of how much
// writers differ in it (the spread of the per-writer means over a population of writers), as the
// root mean square over the features: 0 is the same hand; two different writers are about 1.4 apart
// on average (the difference of two independent draws has sqrt(2) times the spread).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace style_bench {

constexpr size_t kFeatures = 5;
using Features = std::array<double, kFeatures>;
inline const std::array<const char*, kFeatures> kFeatureNames = {"slant", "width", "extent",
                                                                 "lifts", "path"};

// The features of one line; `x_height_mm` is the size it was written at.
Features line_features(const ink::Ink& line, double x_height_mm);
// The mean over lines.
Features mean_features(const std::vector<ink::Ink>& lines, double x_height_mm);
// The spread of per-writer means (standard deviation per feature, over the writers).
Features writer_spread(const std::vector<Features>& writer_means);
// RMS over the features of (a - b) / spread.
double style_distance(const Features& a, const Features& b, const Features& spread);

}  // namespace style_bench
