// A mail merge: a template and a table of rows make one document per row, or none at all. Every
// row is checked before any document is made (each field the template names exists, required
// fields are not empty, the engine can write every character), and all the problems found are
// reported together, each naming the row's file line and the column, so that a merge is added to
// a queue whole or not at all.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "merge/csv.h"
#include "merge/document.h"
#include "merge/template.h"
#include "synth/engine.h"

namespace merge {

// The problems of a merge that was refused; what() says how many and lists the first.
struct MergeError : std::runtime_error {
  MergeError(std::vector<std::string> problems, size_t total);
  std::vector<std::string> problems;  // at most MergeOptions::max_problems
  size_t total = 0;                   // every problem found
};

struct MergeOptions {
  std::string format = "card-a6";  // text::page_format name
  std::string engine;              // the engine's name, kept with each document
  synth::Options options;          // options.seed is the merge's base seed
  size_t max_problems = 20;
};

// The seed of the letter on data row `row` (1: the first row after the header): output `row` of
// a SplitMix64 generator started at `base`, kept to 53 bits so that JSON readers in any language
// hold it exactly. Distinct rows get unrelated seeds; the same base and row, the same seed.
uint64_t letter_seed(uint64_t base, size_t row);

// One document per row, titled "row N: <first line of its text>". `return_address` may be null;
// it is a template too, and only envelopes take one. Throws MergeError.
std::vector<Document> make_documents(const CsvTable& data, const Template& body,
                                     const Template* return_address, const MergeOptions& options,
                                     const synth::Engine& engine);

}  // namespace merge
