// A post-trained style (*.psstyle, written by adapt_style): the parameters post-training changed
// or the fitted style vector (a network with style inputs), one of the writer's lines for
// priming, and the fingerprint of the base network they belong to.
// The same versioned container as the network (model_file.h), with "kind": "style".
#pragma once
#include <map>
#include <string>

#include "synth/rnn/model_file.h"
#include "synth/rnn/network_shape.h"
#include "synth/rnn/sampler.h"

namespace synth::rnn {

constexpr int kStyleFileVersion = 1;

struct StyleFile {
  std::string name;
  std::string base_fingerprint;              // model_fingerprint() of the base network
  Priming priming;                           // one of the writer's lines (x-heights)
  std::map<std::string, Tensor> parameters;  // adapted values by parameter name; may be empty
  std::vector<float> style_vector;           // the writer's fitted style vector; empty: none
  nlohmann::json record;                     // how it was made (steps, losses, options)
};

// A hash of the network's sizes, alphabet, normalisation and every parameter: two files with the
// same fingerprint are the same network.
std::string model_fingerprint(const ModelFile& model);

// Written to `path + ".tmp"` and renamed, so it is whole or absent.
void save_style_file(const StyleFile& style, const std::string& path);
// Throws ModelError: not a style file, another version, damaged, or made from another base network
// than `base` (the message says so and how to make it again).
StyleFile load_style_file(const std::string& path, const ModelFile& base);

// The base network with the style's parameters in place of its own.
ModelFile apply_style(const ModelFile& base, const StyleFile& style);

}  // namespace synth::rnn
