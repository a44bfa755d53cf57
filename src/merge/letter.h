// A document written as ink on its page: the text laid out in the format's text zone (a card's
// writing area, an envelope's address block) and the return address in its zone, by the same
// text -> ink layout as `penscript write`, with the document's engine options and seed.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "ink/ink.h"
#include "merge/document.h"
#include "synth/engine.h"
#include "text/page_format.h"

namespace merge {

// A letter that does not fit its zone (too many lines for an envelope's address block, a message
// longer than its card).
struct FitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Letter {
  text::PageFormat format;
  ink::Ink ink;  // the format's page mm, origin at its top-left, y down
};

// The return address is written at 0.8 of the text's x-height, as a sender's line is smaller.
// Throws FitError, or text::TextError for text the engine cannot write.
Letter write_letter(const Document& document, synth::Engine& engine);

// Every document written, or MergeError naming each one that failed (its title) and a format the
// bed (bed_width_mm x bed_height_mm past the page offset) cannot take; nothing half done.
std::vector<Letter> write_letters(const std::vector<Document>& documents, synth::Engine& engine,
                                  double bed_width_mm, double bed_height_mm,
                                  size_t max_problems = 20);

}  // namespace merge
