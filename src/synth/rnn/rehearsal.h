// Rehearsal lines for post-training (adapt.h): lines like the pretraining corpus's (the shipped
// stroke fonts in the hands of synthetic writers, as `penscript corpus` makes them), mixed into
// every post-training batch so the network keeps practising legible text of every kind while it
// learns one writer from a handful of lines. Without them, a dozen lines of one hand pull the
// network away from writing other texts at all (docs/training.md, CER 81-87 %).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "synth/rnn/style_sample.h"

namespace synth::rnn {

// `count` lines, each by a different synthetic writer of the shipped fonts (font::shipped_fonts(),
// the pretraining fonts), at x-height 2.5 mm (StyleSample::x_height set), deterministic from
// `seed`. Texts come from the corpus's text generator when `words_path` can be read, else from
// `fallback_texts` (cycled; e.g. the writer's own lines' texts), and also when a generated text has
// a character outside `alphabet` (the network's; "" = any). At most `max_chars` characters.
// Throws std::invalid_argument when count > 0 and there is no text to write.
std::vector<StyleSample> rehearsal_samples(
    size_t count, uint64_t seed, const std::vector<std::string>& fallback_texts,
    const std::string& alphabet = "", size_t max_chars = 40,
    const std::string& words_path = "/usr/share/dict/american-english");

}  // namespace synth::rnn
