// What a network is, apart from its weights: sizes, alphabet, normalisation, and the names and
// shapes of its parameters. Shared by the trainer (libtorch) and the sampler (Eigen), so both
// agree on one layout and a file that does not match is refused with a clear message.
//
// The network is Graves (2013) section 5: input (dx, dy, eos) -> LSTM 1 (also sees the previous
// window) -> attention window of K Gaussians over the one-hot characters -> LSTM 2..L (each sees
// the input, the layer below and the window) -> a mixture density layer over all hidden layers
// (M bivariate Gaussians with correlation, and an end-of-stroke Bernoulli).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "synth/rnn/model_file.h"

namespace synth::rnn {

struct Sizes {
  int hidden = 256;   // units per LSTM layer
  int layers = 2;     // LSTM layers (the window sits after the first)
  int window = 10;    // K attention Gaussians
  int mixtures = 20;  // M output Gaussians
  // S: the length of the per-writer style vector, an extra input of every LSTM layer (its columns
  // last in each w_ih). 0 = none, as in every file from before it existed.
  int style = 0;
};

// Offsets are measured in x-heights and normalised: (d - mean) / std per axis.
struct Normalisation {
  std::array<float, 2> mean{0, 0};
  std::array<float, 2> std{1, 1};
};

struct ModelInfo {
  Sizes sizes;
  std::string alphabet;  // the characters the network knows, printable ASCII, in index order
  Normalisation norm;
  // Where the training writers' style vectors lie, per dimension (empty when S = 0 or unknown), so
  // a sampler can draw a plausible writer that never was.
  std::vector<float> style_mean, style_std;
};

// Output layout: [eos logit, pi(M), mu_x(M), mu_y(M), log sigma_x(M), log sigma_y(M), rho(M)].
inline int output_size(const Sizes& s) {
  return 1 + 6 * s.mixtures;
}
inline int input_size() {
  return 3;
}

// Parameter names and shapes in a fixed order. LSTM gates are ordered i, f, g, o (as libtorch).
// Input columns: l1_w_ih [x (3) | window (A) | style (S)], ln_w_ih [x | h_{n-1} | window | style].
std::vector<std::pair<std::string, std::vector<int64_t>>> parameter_shapes(const ModelInfo& info);

nlohmann::json info_to_json(const ModelInfo& info);
ModelInfo info_from_json(const nlohmann::json& header, const std::string& path);  // ModelError
// Throws ModelError unless every parameter ("p/<name>") is present with the right shape.
void check_parameters(const ModelFile& file, const ModelInfo& info, const std::string& path);

// The printable ASCII characters (space to tilde) that `text` holds and `alphabet` does not, each
// once, in order of appearance.
std::string unknown_characters(const std::string& alphabet, const std::string& text);
bool is_printable_ascii(char c);

}  // namespace synth::rnn
