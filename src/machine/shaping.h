// Job shaping for the machine (issue #9): before a page becomes steps, its ink is simplified to the
// machine's resolution and the strokes of each line are drawn in the order that needs the least
// pen-up travel (src/ink/simplify.h). `penscript write` and the server's jobs do both unless told
// not to; the benchmarks measure each part (docs/benchmarks.md).
#pragma once
#include <vector>

#include "ink/ink.h"
#include "ink/simplify.h"
#include "profile.h"

namespace machine {

struct ShapeOptions {
  bool simplify = true;
  bool order = true;
  bool allow_reverse = false;             // order: a stroke may be drawn end to start
  ink::SimplifyOptions simplify_options;  // see shape_options()
};

// Both on, the simplification at the profile's resolution: no point is dropped that would move the
// line by more than half a step, and no segment is shorter than two steps.
ShapeOptions shape_options(const Profile& profile);

// `groups`: the line of each stroke; when empty (or of the wrong size) the lines are inferred from
// the line pitch. Every stroke is kept, with its own pen drop and lift.
ink::Ink shape_page(const ink::Ink& page, const ShapeOptions& options, double line_pitch_mm,
                    std::vector<int> groups = {});

}  // namespace machine
