// How a network's training lines were sampled, so that every line it reads later (a priming
// style, a writer's samples for post-training) has the point density it learnt from: the network
// reads point density as the pen's speed.
#pragma once
#include <array>
#include <vector>

#include "ink/ink.h"
#include "synth/rnn/model_file.h"

namespace synth::rnn {

struct Resampling {
  double spacing = 0.12;         // x-heights between kept points (a network trained in space)
  double points_per_second = 0;  // > 0: trained on points sampled in time at this rate
};

// From the model's header: points_per_second when it has one, else the corpus record's spacing
// (0.12, the PrepareOptions default, for a file without either).
Resampling model_resampling(const ModelFile& model);

// Ink in x-heights (baseline y = 0) as the [x, y, eos] points the network reads, and the spacing
// prepare_line() must then keep them at. A network trained in time gets each stroke resampled at
// its rate (spacing 0: keep them all) when the ink has time stamps; ink without them is spaced as
// the training points were at their median step.
struct NetworkPoints {
  std::vector<std::array<float, 3>> points;
  double spacing = 0;
};
NetworkPoints network_points(const ink::Ink& ink_in_x_heights, const Resampling& resampling);

}  // namespace synth::rnn
