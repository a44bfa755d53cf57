// Giving a trained network style inputs (layout.h, Sizes::style): every LSTM layer's input
// weights get S more columns, all zero, so the widened network computes what it did before
// whatever style vector it reads, until training moves those columns. The warm start of
// `penscript train --init MODEL --style-size S` from a network without them.
#pragma once
#include "synth/rnn/model_file.h"

namespace synth::rnn {

// `model` (a network without style inputs) with `style` zero columns appended to every w_ih and
// the header's sizes saying so; its other tensors (moments, tables) are dropped. Throws ModelError
// if `model` is no network or already has style inputs, std::invalid_argument for style < 1.
ModelFile with_style_inputs(const ModelFile& model, int style);

}  // namespace synth::rnn
