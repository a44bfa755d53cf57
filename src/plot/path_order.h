// Stroke order for less pen-up travel: the pen should not cross the page between strokes that are
// next to each other. Greedy nearest neighbour (any stroke may be drawn backwards) over a spatial
// grid, so 10,000 strokes take milliseconds, then optionally 2-opt, which reverses runs of strokes
// while that shortens the travel.
#pragma once
#include <cstddef>

#include "geometry.h"
#include "ink/ink.h"

namespace plot {

struct OrderOptions {
  bool allow_reverse = true;   // a stroke may be drawn end to start
  bool two_opt = false;        // improve the greedy tour by reversing runs (needs allow_reverse)
  size_t two_opt_window = 64;  // how far ahead 2-opt looks for a partner, in strokes
  int two_opt_passes = 8;      // at most this many sweeps (each stops early when nothing improves)
  Vec2 start{0, 0};            // where the pen is before the first stroke (the machine's home)
};

struct OrderReport {
  size_t strokes = 0;
  size_t reversed = 0;
  double pen_up_before_mm = 0;  // travel from `start` through the strokes in the given order
  double pen_up_after_mm = 0;
};

// Pen-up travel: from `start` to the first stroke, then from each stroke's end to the next's start.
double pen_up_distance(const ink::Ink& ink, Vec2 start = {0, 0});

// The same strokes (each possibly reversed: its points in the opposite order, times mirrored so
// they still grow), in a new order. Empty strokes are dropped. `text` is kept.
ink::Ink order_strokes(const ink::Ink& ink, const OrderOptions& options = {},
                       OrderReport* report = nullptr);

}  // namespace plot
