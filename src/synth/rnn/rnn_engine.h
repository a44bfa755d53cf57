// The network as a handwriting engine (synth/engine.h): loads the shipped model
// (data_dir()/models/handwriting.psrnn) or a given file, and writes lines as one batch.
#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "synth/engine.h"
#include "synth/rnn/symbol_fallback.h"

namespace synth::rnn {

// The network the engine loads: $PENSCRIPT_MODEL when set (another network, e.g. one in
// training), else the shipped model, paths::data_dir() + "/models/handwriting.psrnn".
std::string default_model_path();

// Lines longer than this are written in pieces of whole words of at most this many characters
// (line_pieces.h). Chosen on bench/rnn's tuning sentences and the valid writers
// (docs/benchmarks.md, "Long lines in pieces"): on the UNIPEN network primed with a person's line,
// CER 38.8 % -> 26.0 % at bias 1.5 with 16, and told from the valid writers' lines 0.62 -> 0.59;
// the font-trained network's CER unchanged.
constexpr size_t kPieceChars = 16;

// Throws ModelError (a std::runtime_error) with a clear message if the model file is missing, of
// another version, or does not match its sizes. `piece_chars` 0 writes every line whole.
// `font_chars`: the symbols the font engine writes instead of the network (symbol_fallback.h;
// "" = the network writes everything).
std::unique_ptr<Engine> make_rnn_engine();
std::unique_ptr<Engine> make_rnn_engine(const std::string& model_path, int threads = 2,
                                        size_t piece_chars = kPieceChars,
                                        const std::string& font_chars = kFontFallbackChars);

}  // namespace synth::rnn
