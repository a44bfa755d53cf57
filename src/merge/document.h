// One letter of a merge, everything needed to write it again identically: the text (a card's
// message, or an envelope's address), the return address, the page format, the engine and its
// options, and the letter's own seed. A fleet queue stores documents as JSON (docs/merge.md gives
// the format); from_json refuses anything it would have to guess.
#pragma once
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "synth/engine.h"

namespace merge {

struct DocumentError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Document {
  std::string title;           // "row 7: Ada Lovelace"
  size_t row = 0;              // the data row (1: the first row after the header); 0: not merged
  size_t line = 0;             // the file line the row starts on
  std::string format;          // a text::page_format name: "card-a6", "envelope-dl", ...
  std::string text;            // lines separated by "\n"
  std::string return_address;  // envelopes only; "" for none
  std::string engine;          // "font", "rnn"
  synth::Options options;      // x-height, bias, temperature, style, and the letter's seed
};

constexpr int kDocumentVersion = 1;

nlohmann::json to_json(const Document& d);
Document document_from_json(const nlohmann::json& j);  // throws DocumentError naming the key

// A file of documents: {"penscript": "documents", "version": 1, "documents": [...]}.
nlohmann::json documents_to_json(const std::vector<Document>& documents);
std::vector<Document> documents_from_json(const nlohmann::json& j);

}  // namespace merge
