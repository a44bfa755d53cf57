// What makes a line look written by a person, as numbers per line of ink (mm, y down, baseline at
// y = 0), so that generated lines can be compared with people's lines of the same text:
//   slant, width, extent, lifts, path  bench/style's features (style_measure.h), reused as they
//   are; curvature    how much the pen turns per x-height of pen-down path (radians), on the
//   strokes
//                resampled to kSpacingXh so the point density of a source does not decide it;
//   sharp_turns  corners per x-height of path: places where the direction, over kChordXh either
//                side, turns by more than 90 degrees (a run of such points counts once);
//   stroke       the median pen-down length of a stroke, x-heights;
//   speed        pen-down path per second of pen-down time, x-heights per second; NaN when the
//                ink has no time stamps (every t equal), as the font-trained network's.
#pragma once
#include <array>
#include <vector>

#include "ink/ink.h"

namespace humanlike {

constexpr size_t kFeatures = 9;
using Features = std::array<double, kFeatures>;
inline const std::array<const char*, kFeatures> kFeatureNames = {
    "slant", "width", "extent", "lifts", "path", "curvature", "sharp_turns", "stroke", "speed"};
enum Feature : size_t { kCurvature = 5, kSharpTurns = 6, kStrokeLength = 7, kSpeed = 8 };

constexpr double kSpacingXh = 0.1;  // resampling spacing for the turning features, x-heights
constexpr double kChordXh = 0.3;    // the chord either side of a point that a sharp turn is over

// A stroke resampled to points `spacing` apart along its path (the first point kept; the last
// one only when a whole step fits). A stroke shorter than `spacing` keeps its first point.
ink::Stroke resample(const ink::Stroke& stroke, double spacing);

Features line_features(const ink::Ink& line, double x_height_mm);

// Time stamps for ink recorded at `rate_hz` points per second within strokes (the corpus records
// carry none): t = point index / rate, each stroke after the previous one's last point.
void stamp_times(ink::Ink& line, double rate_hz);

}  // namespace humanlike
