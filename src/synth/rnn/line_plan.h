// How the engine writes a document: every line cut into parts, each written by the network or by
// the font engine, then set side by side. Long lines go in pieces of whole words (line_pieces.h),
// symbols the network draws badly go to the font (symbol_fallback.h); blank lines have no part.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace synth::rnn {

// The gap between two pieces of a line when no piece has two words to measure the hand's own
// spacing by (line_pieces.h): the median word gap of the valid writers' lines, 1.1 x-heights.
constexpr double kPieceGapXHeights = 1.1;
// The gap between a font-written symbol and the network's ink it touches inside a word ("$56"),
// in x-heights: about a letter's own gap in the network's hand.
constexpr double kLetterGapXHeights = 0.3;
// Network part k of line i samples from stream i + k * this (Sampler::sample's line_ids): apart
// from every line's own, whatever the document's length; a line's first part is the line's own.
constexpr size_t kPieceStreamStride = size_t(1) << 32;

struct LinePart {
  size_t line = 0;
  bool by_font = false;
  bool joined = false;  // a letter's gap before it, not a word's
};

struct LinePlan {
  std::vector<LinePart> parts;                         // in order, line by line
  std::vector<std::string> network_texts, font_texts;  // the parts' texts, in the same order
  std::vector<size_t> stream_ids;                      // network_texts' random streams
};

// `piece_chars` 0 keeps lines whole; `font_chars` "" gives the network every character.
LinePlan plan_lines(const std::vector<std::string>& lines, size_t piece_chars,
                    const std::string& font_chars);

// One ink per line from the parts' ink (`network` and `font` in the plan's order, each starting
// at x = 0 on the baseline): one part as it is, more side by side, a word's gap apart (the
// median the network's own parts have, over the document) or a letter's where joined.
std::vector<ink::Ink> assemble_lines(const std::vector<std::string>& lines, const LinePlan& plan,
                                     std::vector<ink::Ink> network, std::vector<ink::Ink> font,
                                     double x_height_mm);

}  // namespace synth::rnn
