// The network as a handwriting engine (synth/engine.h): loads the shipped model
// (data_dir()/models/handwriting.psrnn) or a given file, and writes lines as one batch.
#pragma once
#include <memory>
#include <string>

#include "synth/engine.h"

namespace synth::rnn {

// The shipped model's path: paths::data_dir() + "/models/handwriting.psrnn".
std::string default_model_path();

// Throws ModelError (a std::runtime_error) with a clear message if the model file is missing, of
// another version, or does not match its sizes.
std::unique_ptr<Engine> make_rnn_engine();
std::unique_ptr<Engine> make_rnn_engine(const std::string& model_path, int threads = 2);

}  // namespace synth::rnn
