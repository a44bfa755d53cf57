// Two traces of the same job compared stroke by stroke (issue 10): was every stroke drawn once, in
// order? A stroke matches another when each point of either lies within `tolerance_mm` of the
// other's polyline and they start and end at the same place; the drawn strokes are walked in order
// against the reference's.
#pragma once
#include <cstddef>

#include "ink/ink.h"

namespace bench {

struct StrokeMatch {
  size_t reference = 0, drawn = 0;  // strokes in each
  size_t matched = 0;               // drawn strokes that are the next reference stroke
  size_t lost = 0;                  // reference strokes never drawn
  size_t doubled = 0;               // drawn strokes that repeat the reference stroke just drawn
  size_t extra = 0;                 // drawn strokes that are no reference stroke at all
  bool same() const { return lost == 0 && doubled == 0 && extra == 0 && matched == reference; }
};

// The largest distance from a point of `a` to the polyline `b` (mm).
double distance_to_stroke(const ink::Stroke& a, const ink::Stroke& b);
bool same_stroke(const ink::Stroke& a, const ink::Stroke& b, double tolerance_mm);
StrokeMatch match_strokes(const ink::Ink& reference, const ink::Ink& drawn, double tolerance_mm);

}  // namespace bench
