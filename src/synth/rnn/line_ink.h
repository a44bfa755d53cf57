// From the network's pen moves to a line of ink: millimetres, the line starting at x = 0 and its
// baseline, estimated from the generated ink, at y = 0.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace synth::rnn {

// Offsets in x-heights ([dx, dy, eos], eos = the pen lifts after this point) to strokes in mm.
// A network trained on points sampled in time (`points_per_second` > 0, its header says so) moves
// the pen one sample per step, so its ink gets real time stamps: 1/rate per step on the paper and,
// for each lift, a pause estimated from the jump (the network does not model time in the air).
// Otherwise t stays 0.
ink::Ink offsets_to_ink(const std::vector<std::array<float, 3>>& offsets, double x_height_mm,
                        const std::string& text, double points_per_second = 0);

// The estimated time in the air for a jump of `x_heights` between two strokes.
double pen_up_seconds(double x_heights);

// The baseline of a line of ink (y down) as y = offset + slope * x: a fit through the bottoms of
// the strokes (local maxima of y), leaving out descenders and dots far from the median bottom.
struct Baseline {
  double offset = 0, slope = 0;
};
Baseline estimate_baseline(const ink::Ink& ink, double x_height_mm);

// Moves the ink so it starts at x = 0 and its estimated baseline is y = 0 (removing a slant of
// the baseline, not of the letters).
void place_on_baseline(ink::Ink& ink, double x_height_mm);

}  // namespace synth::rnn
