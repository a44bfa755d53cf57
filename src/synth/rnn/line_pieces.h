// Long lines written in pieces. The network loses its size along a long line: unprimed, the
// words after the first 20 or so characters come out smaller and smaller until they are
// scrawls (docs/benchmarks.md, "Human-likeness"). So the engine writes a long line as pieces of
// whole words, each sampled from the same style and priming, and sets them side by side with the
// hand's own word gap between them, as a person's pen lifts between words.
#pragma once
#include <string>
#include <vector>

#include "ink/ink.h"

namespace synth::rnn {

// `text` split at spaces into pieces of at most `max_chars` characters each; a word longer than
// that is a piece of its own. The spaces split at are dropped (join_pieces() puts a gap there);
// other spaces stay in their piece. 0 = one piece, the whole text.
std::vector<std::string> split_into_pieces(const std::string& text, size_t max_chars);

// The gaps between the words of a line of ink, in mm: its strokes' extents along x merged where
// they overlap, and of the gaps between them the `spaces` widest (a line of n words has n - 1
// spaces; the narrower gaps are inside words). Fewer when the ink has fewer gaps.
std::vector<double> word_gaps(const ink::Ink& ink, size_t spaces);

// The gap to set between pieces: the median word gap the pieces' own words have (each piece's
// `text` says how many spaces it has), over every piece of a document, so a hand that spaces its
// words widely keeps doing so between pieces; `fallback_mm` when no piece has two words.
double piece_gap(const std::vector<ink::Ink>& pieces, double fallback_mm);

// The pieces' ink, each starting at x = 0 with its baseline at y = 0, as one line: piece k
// `gaps_mm[k - 1]` after the right edge of the one before (a word's gap, or a letter's inside a
// word where a symbol was written apart). Time stamps, when the pieces have them, go on from the
// previous piece's last point after the pause of a jump of that gap.
ink::Ink join_pieces(const std::vector<ink::Ink>& pieces, const std::vector<double>& gaps_mm,
                     double x_height_mm, const std::string& text);

}  // namespace synth::rnn
