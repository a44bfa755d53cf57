#include "synth/rnn/symbol_fallback.h"

#include <cctype>

namespace synth::rnn {

std::vector<TextRun> split_font_runs(const std::string& piece, const std::string& fallback) {
  if (fallback.empty() || piece.find_first_of(fallback) == std::string::npos)
    return {{piece, false, false}};
  // Which characters the font writes: the fallback ones and the punctuation next to them.
  const auto punctuation = [](char c) { return std::ispunct(static_cast<unsigned char>(c)) != 0; };
  std::vector<bool> font(piece.size(), false);
  for (size_t i = 0; i < piece.size(); ++i) font[i] = fallback.find(piece[i]) != std::string::npos;
  for (size_t i = 1; i < piece.size(); ++i)
    if (font[i - 1] && punctuation(piece[i])) font[i] = true;
  for (size_t i = piece.size() - 1; i-- > 0;)
    if (font[i + 1] && punctuation(piece[i])) font[i] = true;

  std::vector<TextRun> runs;
  bool word_gap = false;  // a space since the last run's last character
  for (size_t i = 0; i < piece.size(); ++i) {
    if (piece[i] != ' ') {
      TextRun* last = runs.empty() ? nullptr : &runs.back();
      if (last && last->by_font == font[i] && !word_gap) {
        last->text += piece[i];
      } else if (last && !last->by_font && !font[i]) {
        last->text += ' ' + std::string(1, piece[i]);  // a space between the network's words
      } else {
        runs.push_back({std::string(1, piece[i]), bool(font[i]), last && !word_gap});
      }
      word_gap = false;
      continue;
    }
    word_gap = true;
  }
  return runs;
}

}  // namespace synth::rnn
