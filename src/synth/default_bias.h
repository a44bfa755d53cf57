// The neatness every command, the web UI and a merge row start from. For the shipped network,
// trained on people, 1.5 read a third better than 0.75 (Tesseract CER 22 % against 32 %) and
// looked about as human (told from people 0.71 against 0.68), on tuning data: the valid writers
// and bench/rnn's tuning sentences (docs/benchmarks.md, "The default neatness"). The font engine
// writes its usual variation here (font::variation_from_bias()). Its own header so that the
// sampler, the font layout and the corpus need not include the engine interface for it.
#pragma once

namespace synth {

constexpr double kDefaultBias = 1.5;

}  // namespace synth
