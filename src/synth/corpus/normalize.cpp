// Real handwriting brought to the corpus's frame: baseline at y = 0, one scale (the x-height).
#include <algorithm>
#include <cctype>

#include "corpus.h"
#include "ink/ink.h"
#include "synth/corpus/percentile.h"

namespace synth::corpus {
namespace {

constexpr double kCoreSpreadInXHeights = 0.95;

}  // namespace

bool mostly_capitals(const std::string& text) {
  size_t lower = 0, other = 0;
  for (char c : text) {
    if (std::islower(static_cast<unsigned char>(c)))
      ++lower;
    else if (std::isupper(static_cast<unsigned char>(c)) ||
             std::isdigit(static_cast<unsigned char>(c)))
      ++other;
  }
  return lower * 3 < other;  // fewer than a quarter lower case
}

void normalize_line(ink::Ink& ink, double x_height_mm) {
  std::vector<double> ys;
  double min_x = 1e300;
  for (const auto& s : ink.strokes) {
    for (const auto& p : s) {
      ys.push_back(p.y);
      min_x = std::min(min_x, p.x);
    }
  }
  if (ys.size() < 2) return;
  // Most ink lies in the core band between baseline and x-height; ascenders and descenders are
  // the few points outside it. The spread between the 20th and 85th percentiles of y is 0.95
  // x-heights on the training corpus (median over 2000 held-out lines of `penscript corpus
  // --lines 40000 --seed 1`, deciles 0.75-1.27; the 85th percentile lies 0.03 x-heights from the
  // baseline), so a line scaled by it is the size the network was trained on. (It was 1.15, a
  // guess, which made primed and adapted lines 1.2x too large; docs/training.md.)
  double base = percentile(ys, 0.85);
  double top = percentile(ys, 0.20);
  double core = (base - top) / kCoreSpreadInXHeights;
  double k = core > 1e-9 ? x_height_mm / core : 1.0;
  for (auto& s : ink.strokes) {
    for (auto& p : s) {
      p.x = (p.x - min_x) * k;
      p.y = (p.y - base) * k;
    }
  }
}

void normalize_text_line(ink::Ink& ink, const std::string& text, double x_height_mm) {
  normalize_line(ink, x_height_mm);
  // In a line of capitals and digits the core band is the capitals' height, which
  // normalize_line() took for the x-height: the line is enlarged so its capitals stand as tall as
  // capitals do beside small letters.
  if (mostly_capitals(text)) ink::scale(ink, kCapitalsInXHeights);
}

}  // namespace synth::corpus
