// The legibility pipeline every CER figure uses (font engine and network alike): the ink drawn at
// the fixed scale of sentences.h as a black-on-white SVG, rasterised with rsvg-convert and read
// with `tesseract --psm 13`. One copy, so every benchmark rasterises identically by construction.
#pragma once
#include <string>
#include <vector>

#include "ink/ink.h"

namespace legibility {

// The standard output of a shell command; "" when it cannot be started. Its exit status is not
// looked at: a missing tool reads as nothing, which scores as a CER of 100 %.
std::string run(const std::string& command);

// The ink as an SVG in pixels at the fixed scale (kLinePx per kLineInXh x-heights, kStrokePx
// lines, a 20 px white margin); a one-point stroke becomes a half-pixel dot so it is drawn.
std::string render_svg(const ink::Ink& ink, double x_height_mm);

// What Tesseract reads in the ink rendered by render_svg. Leaves DIR/NAME.svg and DIR/NAME.png
// behind for looking at; DIR must exist.
std::string ocr(const ink::Ink& ink, double x_height_mm, const std::string& dir,
                const std::string& name);

// Edits and reference characters summed over many lines: the CER of a set is the total edits
// over the total characters, not the mean of the lines' rates.
struct CerTally {
  size_t edits = 0, chars = 0;
  void add(const std::string& reference, const std::string& read);
  double percent() const;  // 100 * edits / chars; 0 with nothing added
};

}  // namespace legibility
