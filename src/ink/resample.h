// Resampling ink in time: the points a tablet sampling at a fixed rate would have recorded.
#pragma once
#include "ink/ink.h"

namespace ink {

// The stroke at `rate` points per second, linear between its points in time; its first and last
// points are kept. A stroke whose t does not rise (no time stamps) comes back as it is.
Stroke resample_in_time(const Stroke& stroke, double rate);

// Whether the ink has time stamps: t rises within its strokes.
bool has_time(const Ink& ink);

}  // namespace ink
