// A line of a writer's handwriting for post-training (adapt.h), and the checks that say before any
// training whether the network can learn from it. No libtorch here: the web server checks the
// lines it will post-train on with these, in the process that has no network training in it.
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/rnn/dataset.h"
#include "synth/rnn/network_shape.h"
#include "synth/rnn/resampling.h"

namespace synth::rnn {

// One line of the person's handwriting: ink in any unit (it is normalised to its own x-height),
// x right, y down, strokes in writing order; `text` is what it says (ink.text is ignored).
struct StyleSample {
  std::string text;
  ink::Ink ink;
  std::string label;  // names the sample in error messages (a file name, a database id)
  // The ink's x-height in its own units when known, its baseline then at y = 0 (corpus lines:
  // 2.5 mm); 0: both estimated from the ink (corpus::normalize_text_line: a line of capitals is
  // taken to be written at capitals' height).
  double x_height = 0;
};

// A sample that cannot train: no text, empty ink, too few points for its text, characters the
// network does not know, too long. The message names the sample and says what is wrong.
struct SampleError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Checks one sample against the network's alphabet, and its number of points for its text as
// the network reads it, resampled as its training lines were (model_resampling()); throws
// SampleError, the message starting with `name`.
void check_sample(const StyleSample& sample, const ModelInfo& info, const Resampling& resampling,
                  const std::string& name);

// The sample in x-heights, baseline at y = 0, starting at x = 0, as the network reads it.
NetworkPoints sample_points(const StyleSample& sample, const Resampling& resampling);

// The sample as the network reads it: x-heights, resampled as its training lines were
// (model_resampling()).
Line sample_line(const StyleSample& sample, const Resampling& resampling);

// Which of `candidates` (indices into `samples`) to prime with: the one that shows most of the
// hand the network will write, i.e. the most distinct small letters (text is mostly lower case,
// and a line of capitals shows none of them), then the most distinct characters, then the
// shorter. `candidates` must not be empty.
size_t priming_choice(const std::vector<StyleSample>& samples,
                      const std::vector<size_t>& candidates);

}  // namespace synth::rnn
