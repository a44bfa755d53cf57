// Post-training (issue #7): adapts the pretrained network to one person's handwriting from a few
// of their lines, on the CPU, in minutes. The result is a style file that the rnn engine loads
// with `--style NAME`: the adapted parameters (only the part of the network that was trained),
// one of the person's lines for priming, and the fingerprint of the base network it was adapted
// from (a style of another base network is refused). libtorch stays behind this header:
// adapt_style() is in penscript_rnn_torch (linked into the penscript-torch helper, tests and
// benchmarks); the types and parse_trainable() are in penscript_rnn, and a process without libtorch
// (penscript serve) runs adapt_style() in the helper through adapt_process.h.
//
// What keeps a dozen lines from destroying what the network learnt on 12 000 (docs/training.md):
// only the upper part of the network trains by default (the last LSTM layer and the mixture
// output; the first layer and the attention window, which align the pen with the text and so
// carry the legibility, stay frozen), a low learning rate (1e-4: 3e-4 lost legibility), few
// steps, rehearsal (8 lines like the pretraining corpus's, other hands of the shipped fonts, join
// every batch: rehearsal.h), light augmentation (slant, scale and speed jitter of the samples, new
// each step), and early stopping on held-out lines that never train: the file keeps the
// parameters with the best held-out loss, which may be the pretrained ones. An L2 pull towards the
// pretrained weights (L2-SP) is available but off: at 0.1 it did not help (docs/training.md).
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "synth/rnn/style.h"  // style_file_path(), check_style_name()
#include "synth/rnn/style_sample.h"

namespace synth::rnn {

// Which parameters post-training changes (docs/training.md compares them).
enum class Trainable {
  output,  // the mixture-density output layer only
  top,     // the last LSTM layer and the output layer (default)
  all,     // every parameter
  // Only the writer's style vector (a network with style inputs, layout.h Sizes::style): the
  // network stays frozen, so nothing it knew can be forgotten; S numbers fitted by maximum
  // likelihood of the samples, as training fitted each training writer's. No rehearsal (other
  // hands' lines would pull the one vector away from this writer).
  style,
};
// The style-vector fit's own defaults, where the options keep post-training's: Adam on S numbers
// takes larger steps, and more of them are cheap (a step costs a forward and backward pass, with
// no weight gradients to keep).
constexpr int kStyleFitSteps = 300;
constexpr double kStyleFitLearningRate = 0.01;
// "output", "top", "all", "style"; invalid_argument
Trainable parse_trainable(const std::string& name);
std::string trainable_name(Trainable t);

struct AdaptOptions {
  std::string model_path;  // the base network; "" = the shipped model (default_model_path())
  std::string style;       // the style's name: letters, digits, '-', '_' (used for the file name)
  std::string output;      // the style file; "" = style_file_path(style)
  int steps = 40;  // at most this many updates: longer runs lost legibility (docs/training.md)
  double learning_rate = 1e-4;  // 3e-4 lost legibility (docs/training.md)
  double clip_norm = 3.0;
  Trainable trainable = Trainable::top;
  size_t heldout = 1;        // lines held out for early stopping (never trained on); 0 = none
  int validate_every = 5;    // steps between held-out evaluations
  int patience = 6;          // stop after this many evaluations without a better held-out loss
  bool augment = true;       // slant/scale/speed jitter, drawn anew each step
  double max_seconds = 540;  // stop (keeping the best) when the wall clock passes this
  uint64_t seed = 1;         // the held-out choice, the augmentation and the batch order
  int threads = 2;           // libtorch threads
  // L2-SP: lambda * sum ||w - w0||^2 over the trained parameters added to each step's loss (nats
  // per point), w0 the pretrained values; 0 = off.
  double l2_sp = 0;
  // Rehearsal: this many lines like the pretraining corpus's (rehearsal.h), drawn anew each step
  // from a pool, join every batch; 0 = off.
  size_t rehearsal = 8;
};

struct AdaptProgress {
  int step = 0, total = 0;
  double train_loss = 0;      // nats per point of this step's batch (augmented)
  size_t batch_lines = 0;     // lines in this step's batch: the training lines and rehearsal's
  double heldout_loss = 0;    // nats per point of the held-out lines, when evaluated
  bool evaluated = false;     // heldout_loss was computed at this step
  double best_heldout = 0;    // the best so far (step 0 = the pretrained network)
  double rehearsal_loss = 0;  // nats per point of held-out rehearsal lines, when evaluated
  int best_step = 0;
  double seconds = 0;
};

struct AdaptResult {
  std::string path;            // the style file written ("" if nothing was written)
  bool saved = false;          // false only when cancelled before anything better than the base
  bool cancelled = false;      // stopped through `cancel`
  bool stopped_early = false;  // by patience or the time budget
  int steps = 0, best_step = 0;
  double train_before = 0, train_after = 0;      // nats/point on the training lines (no jitter)
  double heldout_before = 0, heldout_after = 0;  // nats/point on the held-out lines (best step)
  // nats/point on rehearsal lines that never train (with rehearsal on), pretrained and kept
  double rehearsal_before = 0, rehearsal_after = 0;
  size_t train_lines = 0, heldout_lines = 0;
  std::vector<size_t> heldout_samples;  // indices into `samples` of the held-out lines
  std::string priming_text;             // the sample kept for priming
  double seconds = 0;
};

// Post-trains the base network on `samples` and writes the style file (atomically: a killed or
// cancelled run never leaves half a file). `progress` (may be empty) is called after every step.
// When `cancel` becomes true the run stops at the next step and saves the best parameters so far
// if they beat the pretrained network on the held-out lines, otherwise writes nothing.
// Throws SampleError for a bad sample (before any training), ModelError for the base network,
// std::invalid_argument for bad options (fewer than heldout + 1 samples, a bad style name).
AdaptResult adapt_style(const AdaptOptions& options, const std::vector<StyleSample>& samples,
                        const std::function<void(const AdaptProgress&)>& progress = {},
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace synth::rnn
