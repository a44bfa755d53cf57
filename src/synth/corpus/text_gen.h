// Lines of text for the corpus: sentences from a word list, plus the things people actually write
// that words alone miss (capitals, digits, dates, addresses, prices, pangrams, every punctuation
// mark), so every printable ASCII character appears many times. Deterministic from the Rng.
#pragma once
#include <string>
#include <vector>

#include "synth/font/rng.h"

namespace synth::corpus {

// Printable-ASCII words from a word list (one per line; Debian's /usr/share/dict). Throws
// CorpusError if the file cannot be read or has fewer than 100 usable words.
std::vector<std::string> load_words(const std::string& path);

class TextGenerator {
 public:
  explicit TextGenerator(std::vector<std::string> words);  // throws CorpusError if empty
  // One line of about `target_chars` characters (at least 1), printable ASCII, no leading or
  // trailing space.
  std::string line(font::Rng& rng, size_t target_chars) const;
  // The whole sentences the generator writes as they are (its pangrams), for benchmarks that must
  // evaluate on texts the network never saw.
  static std::vector<std::string> fixed_texts();

 private:
  std::string word(font::Rng& rng) const;
  std::string sentence(font::Rng& rng, size_t target) const;
  std::string date(font::Rng& rng) const;
  std::string address(font::Rng& rng) const;
  std::string numbers(font::Rng& rng) const;
  std::string symbols(font::Rng& rng) const;
  std::string capitals(font::Rng& rng, size_t target) const;
  std::vector<std::string> words_;
};

}  // namespace synth::corpus
