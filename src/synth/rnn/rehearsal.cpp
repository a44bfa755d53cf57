// Rehearsal lines (rehearsal.h): the corpus generator's recipe (generate.cpp), in memory.
#include "synth/rnn/rehearsal.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "synth/corpus/corpus.h"
#include "synth/corpus/text_gen.h"
#include "synth/font/font_engine.h"
#include "synth/font/font_library.h"
#include "synth/font/rng.h"
#include "synth/font/writer_style.h"

namespace synth::rnn {

std::vector<StyleSample> rehearsal_samples(size_t count, uint64_t seed,
                                           const std::vector<std::string>& fallback_texts,
                                           const std::string& alphabet, size_t max_chars,
                                           const std::string& words_path) {
  std::vector<StyleSample> out;
  if (count == 0) return out;
  std::unique_ptr<corpus::TextGenerator> texts;
  try {
    texts = std::make_unique<corpus::TextGenerator>(corpus::load_words(words_path));
  } catch (const std::exception&) {
    // No word list on this computer: the writer's own texts serve, in other hands.
  }
  if (!texts && fallback_texts.empty())
    throw std::invalid_argument("rehearsal lines need a word list or some texts");
  const auto& fonts = font::shipped_fonts();
  font::FontEngine engine;
  engine.set_sample_rate(100);  // the corpus's rate (CorpusOptions::sample_rate_hz)
  synth::Options eo;
  eo.x_height_mm = 2.5;
  eo.bias = kDefaultBias;  // the corpus's variation
  eo.seed = seed;
  for (size_t i = 0; i < count; ++i) {
    font::Rng rng(font::mix_seed({seed, 0x72656865ull, i}));
    std::string text;
    if (texts) {
      const size_t lo = std::min<size_t>(12, max_chars);
      text = texts->line(rng, lo + rng.index(max_chars - lo + 1));
    }
    const bool known = alphabet.empty() || text.find_first_not_of(alphabet) == std::string::npos;
    if ((text.empty() || !known) && !fallback_texts.empty())
      text = fallback_texts[i % fallback_texts.size()];
    if (text.size() > max_chars) text = text.substr(0, max_chars);
    while (!text.empty() && text.back() == ' ') text.pop_back();
    if (text.empty()) text = "rehearsal";
    // Writers drawn from the seed, not 0..count-1, so another seed gives other hands.
    const int64_t id = int64_t(rng.index(100000));
    const font::WriterStyle writer = font::make_writer(id, fonts);
    StyleSample s;
    s.ink = engine.write_lines_as(writer, {text}, eo, i).at(0);
    s.text = text;
    s.x_height = eo.x_height_mm;
    s.label = "rehearsal line " + std::to_string(i + 1) + " (" + writer.font->name + ")";
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace synth::rnn
