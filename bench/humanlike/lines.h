// The lines compared: the test writers' own lines from the UNIPEN corpus, and every source's line
// of the same texts, written "by" one generated writer per test writer, so that a cross-validation
// fold (a test writer) holds that writer's lines and the generated lines of the same texts.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/corpus/corpus.h"
#include "synth/engine.h"

namespace humanlike {

struct Line {
  ink::Ink ink;  // ink.text is the text
  int writer = -1;
};

// Up to `n` test lines, dealt round-robin over the writers (each writer's lines in an order
// shuffled with `seed`) so that a few prolific writers do not fill the set; only texts of 6 to
// `max_chars` characters that `writable` accepts. Time-stamped at `rate_hz` (the corpus's sampling
// rate).
std::vector<Line> pick_lines(const std::vector<synth::corpus::Record>& records, size_t n,
                             size_t max_chars, double rate_hz, uint64_t seed,
                             const std::function<bool(const std::string&)>& writable);

// `engine`'s lines of the same texts: one call per writer (one document, one hand), seeded with
// `seed` + the writer's number so each writer's texts get their own generated hand (with
// `options.writer` "random", that seed also draws the network's writer).
std::vector<Line> write_like(synth::Engine& engine, const std::vector<Line>& people,
                             synth::Options options, uint64_t seed);

}  // namespace humanlike
