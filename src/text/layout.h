// Text to pages of ink: segmentation into lines (the paper's N characters per line, or the wrap by
// the measured width of the generated ink, so lines end at the margin), then lines placed on pages.
// Each page is one ink::Ink in page millimetres (origin at the page's top-left, y down); text that
// does not fit goes on further pages.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/engine.h"
#include "text/page.h"
#include "text/segment.h"

namespace text {

struct LayoutOptions {
  PageOptions page;
  size_t chars_per_line = 0;  // > 0: the paper's rule; 0: wrap by measured width
  int max_rounds = 4;         // width wrap: re-break rounds before an overlong line is shrunk
};

struct PageInk {
  ink::Ink ink;                    // page millimetres
  std::vector<std::string> lines;  // the text of each written line, in order
};

struct Layout {
  std::vector<PageInk> pages;
  size_t lines = 0;         // written lines over all pages
  size_t shrunk_lines = 0;  // lines still too wide after max_rounds, scaled down to the width
  int rounds = 0;           // width wrap: how many times the engine wrote the text
  double space_mm = 0;      // the width of a space the wrap used
};

// Throws TextError for empty text, text the engine cannot write (naming each character with its
// line and column), or a page too small for one line.
Layout lay_out(const std::string& text, synth::Engine& engine, const synth::Options& options,
               const LayoutOptions& layout);

// Refuses text the engine cannot write: each character once, with where it first appears.
void check_supported(const std::vector<SourceLine>& source, const synth::Engine& engine);

// The distance between the baselines of two lines: line_spacing_mm, or 3.2 x-heights when 0.
double line_pitch_mm(const PageOptions& page, double x_height_mm);

// Width of a line's ink from its origin (x = 0) to its right-most point.
double ink_extent(const ink::Ink& line);

}  // namespace text
