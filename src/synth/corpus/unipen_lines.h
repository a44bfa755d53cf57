// From a UNIPEN segment's raw strokes to a clean corpus line, or the reason it is not one.
//
// Each rule is a named reason, so `penscript corpus --unipen` can count per site what it kept and
// what it dropped and why, and a contact sheet can show both. A kept line is in the corpus's frame
// (corpus.h): millimetres at a common x-height, baseline at y = 0, y down, starting at x = 0, and
// resampled to one rate in time, so the points are what a tablet at that rate would record.
#pragma once
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/corpus/corpus.h"
#include "synth/corpus/unipen.h"

namespace synth::corpus::unipen {

enum class Drop {
  Kept,
  LabelBad,      // the site labelled the segment BAD
  NotPrintable,  // a character outside printable ASCII (or an empty label)
  TooShort,      // fewer characters than a line (a single letter, a short word)
  NoInk,         // no pen-down samples in the range
  NoRate,        // the site gives no sampling rate and no time stamps
  NoPenLifts,    // a whole line in one stroke: the tablet recorded the pen in the air as ink
  TooSparse,     // sampled too slowly to follow the pen
  StrayPoints,   // a stroke far from all the others
  NotOneLine,    // several lines (a list of names in a column, a paragraph)
  TooWide,       // far more ink than the text needs: other ink under this range
  TooNarrow,     // far less ink than the text needs: a misnumbered range
};
constexpr int kDropReasons = 12;
const char* drop_name(Drop d);  // "kept", "label BAD", ...

struct LineOptions {
  double x_height_mm = 2.5;  // the corpus's scale
  // Kept lines are resampled to this many points per second: at 40 a step of the pen is 0.21
  // x-heights at the median (UNIPEN's kept lines), 14 points per character.
  double rate_hz = 40;
  size_t min_chars = 6;
  double min_rate_hz = 40;  // sites sampling slower than this are too sparse
  // Ink width per character, in x-heights: people's lines lie within about 0.9-2.5 (median
  // about 1.5 on the clean sites); outside these bounds the ink is not this text's.
  double min_width_per_char = 0.55, max_width_per_char = 4.0;
  // 2nd-98th percentile of y: a line is about 2.5, a large cursive hand with long loops 5.
  double max_height_x_heights = 6.5;
  // A stroke this far above or below all others (or four times as far beside them) is stray.
  double stray_gap_x_heights = 3.0;
};

struct CleanLine {
  Drop drop = Drop::Kept;
  std::string text;  // detokenised
  Record record;     // kept lines: the corpus record (writer filled in by the caller)
  ink::Ink ink;      // normalised ink (also for most dropped lines), t in seconds, for pictures
  double width_per_char = 0;  // x-heights, when measured
};

// The site's y axis: true when y grows upwards on the tablet. Decided per site by vote_y_up over
// its lines (ascenders and capitals reach further from the core of the writing than descenders).
// Returns +1 for "y grows down", -1 for "up", 0 when the line cannot tell.
int vote_y_down(const std::vector<Component>& strokes);

// Cleans one segment's strokes (from segment_strokes) with its tokenised label and quality.
CleanLine clean_line(const std::vector<Component>& strokes, const std::string& label,
                     const std::string& quality, bool y_up, const LineOptions& options);

// Width of the raw ink over its height, per character of the text (the test that tells the two
// component numberings apart: a line of text reads about 0.2-0.5). 0 when there is no ink.
double raw_width_ratio(const std::vector<Component>& strokes, size_t chars);

}  // namespace synth::corpus::unipen
