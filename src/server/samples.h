// Handwriting samples: one line of a user's writing with its text, as a style's training and
// priming material. What a sample must be to be kept (check_sample), and the files samples come
// from and go to (the project's ink JSON, IAM-OnDB line-stroke XML).
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace server {

// A sample or a sample file that is refused; the message names the problem for the user.
struct SampleError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The limits check_sample applies (docs/web.md, "Checks on samples", explains them).
struct SampleRules {
  size_t max_text_chars = 120;     // one line
  size_t min_points = 10;          // in all, whatever the text
  double min_points_per_char = 2;  // per character that is not a space
  size_t max_points = 20000;       // ~5 minutes of a 60 Hz pen: not one line any more
  // How far from the origin a point may be, in mm, and how late, in s: a line on a canvas or a
  // page, not 1e306 (which becomes inf in any width, and in the stored JSON).
  double max_abs_mm = 10000;
  double max_abs_s = 1e6;
  // Width / (height * characters): how wide each character is, in heights of the line's ink. Real
  // lines measure 0.15-0.9 (narrow "ill." to capitals); outside [min, max] the ink cannot be the
  // text: a fraction of the line was written, or a flat scribble.
  double min_width_per_char = 0.08;
  double max_width_per_char = 3.0;
};

// Style names become file names (the adapted style file, synth/rnn/adapt.h), so they are kept
// plain: 1-40 letters, digits, '-' and '_', starting with a letter or digit. Throws SampleError.
void check_style_name(const std::string& name);

// Throws SampleError naming the first problem: no text, text too long or on several lines, an
// empty canvas, too few points, too many, or a written width that does not fit the text's length.
void check_sample(const ink::Ink& ink, const SampleRules& rules = {});

// The lines in a sample file, each with its text, in millimetres:
// - the project's ink JSON, one line ({"text", "strokes"}), or a list of them: a JSON array, or
//   {"samples": [...]} as export_samples() writes;
// - IAM-OnDB line-stroke XML (<StrokeSet>), scaled to an x-height of 2.5 mm with the baseline at
//   y = 0. A line-stroke file does not hold its text: it is `text`, or the file's one
//   <TextLine text="..."> when it has one (a form with several is refused).
// `text`, when given, also replaces the text of a single ink JSON line that has none.
// Throws SampleError naming the file and what is wrong. Does not check_sample() the lines.
std::vector<ink::Ink> read_sample_file(const std::string& file_name, const std::string& content,
                                       const std::string& text = "");

// One JSON document holding a style's lines: {"style": NAME, "samples": [<ink JSON>...]}, which
// read_sample_file() reads back.
std::string export_samples(const std::string& style, const std::vector<ink::Ink>& lines);

}  // namespace server
