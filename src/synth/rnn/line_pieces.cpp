#include "synth/rnn/line_pieces.h"

#include <algorithm>

#include "synth/rnn/line_ink.h"

namespace synth::rnn {

std::vector<std::string> split_into_pieces(const std::string& text, size_t max_chars) {
  if (max_chars == 0 || text.size() <= max_chars) return {text};
  std::vector<std::string> pieces;
  size_t start = 0;
  while (text.size() - start > max_chars) {
    // The last space that ends a piece of at most max_chars with some ink in it, else the first
    // space after a word too long for a piece.
    const size_t first_ink = text.find_first_not_of(' ', start);
    size_t cut = text.rfind(' ', start + max_chars);
    if (cut == std::string::npos || cut <= first_ink) cut = text.find(' ', first_ink);
    if (cut == std::string::npos) break;
    pieces.push_back(text.substr(start, cut - start));
    start = cut + 1;
  }
  if (start < text.size()) pieces.push_back(text.substr(start));
  return pieces;
}

std::vector<double> word_gaps(const ink::Ink& ink, size_t spaces) {
  std::vector<std::pair<double, double>> extents;
  for (const ink::Stroke& s : ink.strokes) {
    if (s.empty()) continue;
    double lo = s.front().x, hi = s.front().x;
    for (const ink::Point& p : s) {
      lo = std::min(lo, p.x);
      hi = std::max(hi, p.x);
    }
    extents.emplace_back(lo, hi);
  }
  std::sort(extents.begin(), extents.end());
  std::vector<double> gaps;
  double right = 0;
  for (size_t i = 0; i < extents.size(); ++i) {
    if (i > 0 && extents[i].first > right) gaps.push_back(extents[i].first - right);
    right = i == 0 ? extents[i].second : std::max(right, extents[i].second);
  }
  std::sort(gaps.rbegin(), gaps.rend());
  if (gaps.size() > spaces) gaps.resize(spaces);
  return gaps;
}

double piece_gap(const std::vector<ink::Ink>& pieces, double fallback_mm) {
  std::vector<double> gaps;
  for (const ink::Ink& piece : pieces) {
    const size_t spaces = size_t(std::count(piece.text.begin(), piece.text.end(), ' '));
    for (double g : word_gaps(piece, spaces)) gaps.push_back(g);
  }
  if (gaps.empty()) return fallback_mm;
  std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() / 2), gaps.end());
  return gaps[gaps.size() / 2];
}

ink::Ink join_pieces(const std::vector<ink::Ink>& pieces, const std::vector<double>& gaps_mm,
                     double x_height_mm, const std::string& text) {
  ink::Ink line;
  line.text = text;
  bool timed = false;  // a network trained in time stamps its points (line_ink.h)
  for (const ink::Ink& piece : pieces)
    for (const ink::Stroke& s : piece.strokes)
      for (const ink::Point& p : s) timed = timed || p.t > 0;
  double right = 0, last_t = 0;
  for (size_t k = 0; k < pieces.size(); ++k) {
    const ink::Ink& piece = pieces[k];
    const ink::Box box = ink::bounds(piece);
    if (box.empty) continue;
    const bool first = line.strokes.empty();
    const double gap_mm = k > 0 && k - 1 < gaps_mm.size() ? gaps_mm[k - 1] : 0;
    const double dx = first ? -box.min_x : right + gap_mm - box.min_x;
    const double dt = !first && timed ? last_t + pen_up_seconds(gap_mm / x_height_mm) : 0;
    for (const ink::Stroke& s : piece.strokes) {
      ink::Stroke moved = s;
      for (ink::Point& p : moved) {
        p.x += dx;
        p.t += dt;
        last_t = std::max(last_t, p.t);
      }
      line.strokes.push_back(std::move(moved));
    }
    right = box.max_x + dx;
  }
  return line;
}

}  // namespace synth::rnn
