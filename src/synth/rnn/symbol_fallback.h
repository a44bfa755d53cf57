// Symbols the network draws badly, written by the font engine instead. People wrote few of them
// (`$` is in 305 of the shipped network's training lines, `e` in 23 373), and the network turns
// these into scribbles more often than not (docs/benchmarks.md, "Symbols"; chosen by looking at
// lines full of symbols, not on the evaluation sentences); a clean stroke-font symbol in a
// handwritten line reads, a scribble does not. Brackets, `/ \ | _ ^ ? ; :` and the rest of
// punctuation the network writes well enough to keep in its own hand.
#pragma once
#include <string>
#include <vector>

namespace synth::rnn {

// The characters the rnn engine hands to the font engine by default.
inline constexpr const char* kFontFallbackChars = "$%&#@+=<>*~{}`";

// A stretch of a piece's text, written either by the network or by the font engine.
struct TextRun {
  std::string text;
  bool by_font = false;
  bool joined = false;  // no space before it: a letter's gap from the run before, not a word's
};

// `piece` split into runs: every stretch of `fallback` characters is a font run, together with
// the punctuation that touches it ("50%," -> "50" "%,": a lone "," would be a piece the network
// writes badly); the rest are the network's. Spaces between runs are dropped (the next run is then
// not joined); a piece without fallback characters is one network run, the piece itself.
std::vector<TextRun> split_font_runs(const std::string& piece, const std::string& fallback);

}  // namespace synth::rnn
