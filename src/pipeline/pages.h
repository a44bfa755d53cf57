// Text into pages of ink for the machine: the page format from the page options and the machine's
// travel, then the layout (src/text) and the shaping to the machine's resolution
// (machine/shaping.h), so that the preview, the journal and a resume all see what is drawn.
// `penscript write`, the web server and a fleet worker all write a document's text through
// write_text_pages().
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "machine/profile.h"
#include "synth/engine.h"
#include "text/layout.h"
#include "text/page.h"

namespace pipeline {

// The page as a person asks for it, by name and in mm.
struct PageOptions {
  std::string page = "A5";     // A5, A4, Letter or machine (its whole area)
  double margin_mm = 12;       // on every side
  double line_spacing_mm = 0;  // baseline to baseline; 0: 3.2 x-heights
  std::string align = "left";  // left, center or right
  size_t chars_per_line = 0;   // > 0: the paper's rule of N characters per line
  bool shaping = true;  // simplify each page to the machine and order its strokes within lines
};

struct PageFormat {
  text::PageSize size;
  text::LayoutOptions layout;
};

// Throws std::invalid_argument for an unknown page name or alignment.
PageFormat page_format(const PageOptions& options, const machine::Profile& profile);

struct TextPages {
  PageFormat format;
  std::vector<ink::Ink> pages;     // page mm, shaped unless PageOptions::shaping is off
  std::vector<size_t> page_lines;  // lines written on each page
  size_t lines = 0;                // over all pages
  size_t shrunk_lines = 0;         // lines scaled down to fit the width
};

// Text + engine + page options -> pages of ink. Throws what page_format() and text::lay_out() throw
// (an unknown page, empty text, characters the engine cannot write), before any ink is made.
TextPages write_text_pages(const std::string& text, synth::Engine& engine,
                           const synth::Options& options, const PageOptions& page,
                           const machine::Profile& profile);

}  // namespace pipeline
