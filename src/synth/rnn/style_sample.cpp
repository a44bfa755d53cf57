// The checks on a writer's lines (style_sample.h), moved out of adapt.cpp so that code without
// libtorch (the web server) can run them.
#include "synth/rnn/style_sample.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <tuple>

#include "synth/corpus/corpus.h"

namespace synth::rnn {
namespace {

// The limits of one sample (the network trains on lines up to 40-80 characters and 700-800 points).
constexpr size_t kMaxChars = 80;
constexpr size_t kMaxPoints = 1200;
// Fewer prepared points than this per written character cannot be the text (a dot, a dash);
// more than the sampler's runaway limit (40 per character) is not one line of it either.
constexpr double kMinPointsPerChar = 1.0;
constexpr double kMaxPointsPerChar = 40.0;

size_t written_chars(const std::string& text) {
  return size_t(std::count_if(text.begin(), text.end(), [](char c) { return c != ' '; }));
}

}  // namespace

NetworkPoints sample_points(const StyleSample& sample, const Resampling& resampling) {
  ink::Ink ink = sample.ink;
  if (sample.x_height > 0) {
    const ink::Box box = ink::bounds(ink);
    ink::translate(ink, -box.min_x, 0);
    ink::scale(ink, 1.0 / sample.x_height);
  } else {
    corpus::normalize_text_line(ink, sample.text, 1.0);
  }
  return network_points(ink, resampling);
}

void check_sample(const StyleSample& sample, const ModelInfo& info, const Resampling& resampling,
                  const std::string& name) {
  auto fail = [&](const std::string& what) { throw SampleError(name + ": " + what); };
  if (sample.text.find_first_not_of(' ') == std::string::npos)
    fail("no text: a sample must say what it reads (its \"text\")");
  if (sample.text.size() > kMaxChars)
    fail("the text is longer than " + std::to_string(kMaxChars) +
         " characters: one line per sample");
  const std::string unknown = unknown_characters(info.alphabet, sample.text);
  if (!unknown.empty()) fail("characters the network does not know: " + unknown);
  size_t raw = 0;
  for (const ink::Stroke& s : sample.ink.strokes)
    for (const ink::Point& p : s) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail("a point is not a finite number");
      ++raw;
    }
  if (raw < 2) fail("the ink is empty");
  const ink::Box box = ink::bounds(sample.ink);
  if (!(box.width() > 0) || !(box.height() > 0)) fail("the ink has no width or no height");
  if (!(sample.x_height >= 0) || !std::isfinite(sample.x_height)) fail("a bad x-height");
  const Line line = sample_line(sample, resampling);
  for (const auto& o : line.offsets)
    if (!std::isfinite(o[0]) || !std::isfinite(o[1])) fail("the ink cannot be normalised");
  const double chars = double(written_chars(sample.text));
  const double points = double(line.offsets.size());
  if (points < kMinPointsPerChar * chars)
    fail("too little ink for its text (" + std::to_string(line.offsets.size()) + " points for " +
         std::to_string(written_chars(sample.text)) + " characters): is it the right text?");
  if (points > kMaxPointsPerChar * chars + 20 || line.offsets.size() > kMaxPoints)
    fail("too much ink for its text (" + std::to_string(line.offsets.size()) + " points for " +
         std::to_string(written_chars(sample.text)) + " characters): one line, and the right text");
}

Line sample_line(const StyleSample& sample, const Resampling& resampling) {
  const NetworkPoints np = sample_points(sample, resampling);
  PrepareOptions prep;
  prep.x_height_mm = 1;
  prep.spacing = np.spacing;
  return prepare_line(sample.text, np.points, prep);
}

size_t priming_choice(const std::vector<StyleSample>& samples,
                      const std::vector<size_t>& candidates) {
  auto score = [&](size_t i) {
    const std::string& text = samples[i].text;
    const std::set<char> distinct(text.begin(), text.end());
    const auto lower = std::count_if(distinct.begin(), distinct.end(), [](char c) {
      return std::islower(static_cast<unsigned char>(c)) != 0;
    });
    // Larger is better: lower-case letters, then characters, then the shorter line.
    return std::make_tuple(lower, distinct.size(), -static_cast<long>(text.size()));
  };
  size_t best = candidates.front();
  auto best_score = score(best);
  for (size_t i : candidates) {
    const auto s = score(i);
    if (s > best_score) best = i, best_score = s;
  }
  return best;
}

}  // namespace synth::rnn
