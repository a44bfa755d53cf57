#include "synth/rnn/line_plan.h"

#include "synth/rnn/line_pieces.h"
#include "synth/rnn/symbol_fallback.h"

namespace synth::rnn {

LinePlan plan_lines(const std::vector<std::string>& lines, size_t piece_chars,
                    const std::string& font_chars) {
  LinePlan plan;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(' ') == std::string::npos) continue;
    size_t network_parts = 0;
    for (const std::string& piece : split_into_pieces(lines[i], piece_chars)) {
      for (const TextRun& run : split_font_runs(piece, font_chars)) {
        plan.parts.push_back({i, run.by_font, run.joined});
        if (run.by_font) {
          plan.font_texts.push_back(run.text);
        } else {
          plan.network_texts.push_back(run.text);
          plan.stream_ids.push_back(i + network_parts++ * kPieceStreamStride);
        }
      }
    }
  }
  return plan;
}

std::vector<ink::Ink> assemble_lines(const std::vector<std::string>& lines, const LinePlan& plan,
                                     std::vector<ink::Ink> network, std::vector<ink::Ink> font,
                                     double x_height_mm) {
  const double word_gap_mm = piece_gap(network, kPieceGapXHeights * x_height_mm);
  const double letter_gap_mm = kLetterGapXHeights * x_height_mm;
  std::vector<std::vector<ink::Ink>> parts(lines.size());
  std::vector<std::vector<double>> gaps(lines.size());  // before each part after a line's first
  size_t next_network = 0, next_font = 0;
  for (const LinePart& part : plan.parts) {
    if (!parts[part.line].empty())
      gaps[part.line].push_back(part.joined ? letter_gap_mm : word_gap_mm);
    parts[part.line].push_back(
        std::move(part.by_font ? font.at(next_font++) : network.at(next_network++)));
  }
  std::vector<ink::Ink> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (parts[i].size() == 1) {
      parts[i][0].text = lines[i];
      out.push_back(std::move(parts[i][0]));
    } else {
      out.push_back(join_pieces(parts[i], gaps[i], x_height_mm, lines[i]));  // none: blank
    }
  }
  return out;
}

}  // namespace synth::rnn
