// Styles for the network: a sample of handwriting the network reads before writing (priming,
// Graves 5.5), so every line of a document is in that one hand.
#pragma once
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/rnn/network_shape.h"
#include "synth/rnn/resampling.h"
#include "synth/rnn/sampler.h"

namespace synth::rnn {

// The styles: data_dir()/models/styles/<name>.json (ink JSON with its text: priming only) and
// <name>.psstyle (post-trained by `penscript adapt`: adapted parameters and a priming line,
// style_file.h). A name with both is the .psstyle.
std::string styles_dir();
std::vector<std::string> style_names();
// The post-trained style file `style` names (a path ending in .psstyle, or a name with
// styles_dir()/<name>.psstyle), else "".
std::string find_style_file(const std::string& style);
// The style a network writes in when none is asked for: the ink JSON beside its file,
// <model without .psrnn>.style.json (models/handwriting.style.json for the shipped network), so
// each network carries the line chosen for it; "" when there is none (it writes unprimed).
std::string default_style_path(const std::string& model_path);

// Where a post-trained style lives: styles_dir()/<name>.psstyle (data_dir()/models/styles).
// `--style NAME` finds it there; `penscript write/synth --engine rnn --style NAME` then writes with
// the adapted network, primed with the style's line.
std::string style_file_path(const std::string& name);
// Throws std::invalid_argument unless `name` is 1-64 letters, digits, '-' or '_' (and neither
// "none" nor "default").
void check_style_name(const std::string& name);

// `style`: "" for `default_style` (a path, default_style_path() of the network; "" = no priming),
// "none" for no priming, a
// path to an ink JSON file with its "text", or the name of a shipped style. Throws
// std::invalid_argument (unknown style, a style whose text the network cannot read) or
// std::runtime_error (a broken file). `resampling`: how the network's training lines were sampled
// (model_resampling() of its file), so the priming line has the point density it learnt from.
Priming load_style(const std::string& style, const ModelInfo& info,
                   const Resampling& resampling = {}, const std::string& default_style = "");

// Ink in any units to a priming line: baseline at 0, scaled to an x-height of 1.
Priming priming_from_ink(const ink::Ink& source, const ModelInfo& info,
                         const Resampling& resampling = {});

}  // namespace synth::rnn
