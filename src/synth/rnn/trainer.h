// Training the network (libtorch lives behind this header, in trainer.cpp only): Adam with a global
// gradient-norm clip, validation on held-out writers, a CSV loss log, and checkpoints every few
// minutes that resume exactly (weights, Adam moments, data position; the batch order is a function
// of the seed and epoch, and there is no other randomness after initialisation).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "synth/rnn/dataset.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/network_shape.h"

namespace synth::rnn {

struct TrainOptions {
  std::string model_path;       // the weights-only model, rewritten at every checkpoint
  std::string checkpoint_path;  // default: model_path + ".ckpt"
  std::string log_path;         // default: model_path + ".log.csv"
  int64_t steps = 10000;        // train until this many steps in total (a resumed run continues)
  size_t batch = 32;
  // sizes.style > 0 learns a style vector per training writer (a table [writers x S] trained with
  // the network; Line::writer picks the row, a line without a writer reads the zero vector). With
  // init_model_path it may widen a network without style inputs (zero columns: the same function).
  Sizes sizes;
  // L2 penalty on the style vectors: style_l2 * the mean over a batch's lines of |s|^2 joins each
  // step's loss (nats per point), so zero stays the average writer a sampler can start from.
  double style_l2 = 0.01;
  uint64_t seed = 1;
  bool resume = false;  // continue from checkpoint_path (sizes and data come from it)
  // Start from this trained network's weights, sizes, alphabet and normalisation (a warm start:
  // step 0, fresh Adam), instead of random weights. Ignored when resuming.
  std::string init_model_path;
  // With init_model_path: keep its style vectors for the training writers it has a row for, by
  // writer id (so the corpus must number its writers as the warm start's corpus did); other
  // writers start from small random rows. Off: every row starts random.
  bool init_keeps_writers = false;
  // The data's points per second of pen-down time (0: resampled in space, no timing). Written to
  // the model so the sampler can give its ink real time stamps.
  double points_per_second = 0;
  double learning_rate = 1e-3;
  // Lower learning rates for later steps: {step, rate} pairs, the rate from that step on (sorted
  // by step). A schedule in the options, not in the checkpoint, so a resumed run follows it and
  // the recipe that trained a network is its command line.
  std::vector<std::pair<int64_t, double>> learning_rate_from;
  double clip_norm = 3.0;  // global gradient-norm clip
  int threads = 1;
  double checkpoint_minutes = 3;       // wall-clock interval between checkpoints
  int64_t checkpoint_every_steps = 0;  // also checkpoint every N steps (0: by time only)
  int64_t validate_every = 200;
  size_t valid_lines = 256;      // validation uses the first N held-out lines
  nlohmann::json corpus_record;  // copied into the model's header (where the data came from)
  std::function<void(const std::string&)> progress;  // one line per report
};

// "STEP:RATE" items (`penscript train --lr-from`) as learning_rate_from, sorted by step. Throws
// std::invalid_argument naming the item for a malformed one, a step below 1, a negative or
// non-finite rate, or a step given twice.
std::vector<std::pair<int64_t, double>> parse_learning_rate_from(
    const std::vector<std::string>& items);

// The learning rate of step `step` (1-based): the last learning_rate_from entry at or before it,
// else learning_rate.
double learning_rate_at(const TrainOptions& options, int64_t step);

struct TrainResult {
  int64_t steps = 0;
  double train_nats_per_point = 0;
  double valid_nats_per_point = 0, valid_nats_per_line = 0;
  double wall_seconds = 0;
};

// Trains on `train` (alphabet and normalisation are computed from it, unless resuming), validates
// on `valid`. Throws std::runtime_error / ModelError with a clear message.
TrainResult train(const TrainOptions& options, const std::vector<Line>& train,
                  const std::vector<Line>& valid);

// A freshly initialised network (deterministic from the seed), as a model file.
ModelFile initial_model(const ModelInfo& info, uint64_t seed);

// The network's raw outputs (see output_size()) for every point of `example` with the pen moves
// fed in (teacher forcing): outputs[t] predicts offsets[t] from the offsets before it.
// `style`: the style vector the line reads (empty: zero; else the model's style size).
std::vector<std::vector<float>> torch_outputs(const ModelFile& model, const Example& example,
                                              const std::vector<float>& style = {});

// Mean negative log-likelihood in nats per point of `examples` under `model`, every line reading
// `style` (empty: zero).
double torch_loss(const ModelFile& model, const std::vector<Example>& examples,
                  const std::vector<float>& style = {});

// Fine-tuning a trained network on a few lines (post-training, adapt.cpp): Adam on the named
// parameters only, every other parameter frozen (and no gradient is computed for the layers below
// the lowest trained one). The name kStyleParameter trains the style vector (shape [S], zero at
// first) that every line reads, a network with style inputs only. libtorch stays in trainer.cpp.
constexpr const char* kStyleParameter = "style";

class FineTuner {
 public:
  // Throws ModelError for a file that is not a network, std::invalid_argument for an unknown name.
  FineTuner(const ModelFile& base, const std::vector<std::string>& trainable, double learning_rate,
            double clip_norm, int threads);
  ~FineTuner();
  FineTuner(const FineTuner&) = delete;
  FineTuner& operator=(const FineTuner&) = delete;

  // One Adam update on `batch` (all of it at once); returns its loss in nats per point before the
  // update. A non-finite loss or gradient skips the update.
  double step(const std::vector<Example>& batch);
  // Nats per point of `examples` with the current parameters, no update.
  double loss(const std::vector<Example>& examples);
  // L2-SP (Li et al. 2018): from now on every step adds lambda * sum ||w - w0||^2 over the trained
  // parameters to its loss, w0 their values now (the pretrained ones), a pull back towards what
  // the network knew that a dozen lines cannot outweigh. lambda 0 turns it off.
  void anchor(double lambda);
  // sum ||w - w0||^2 now (0 before anchor()); the penalty is lambda times this.
  double anchor_distance() const;
  // The trained parameters' current values, by name (without the "p/" prefix).
  std::map<std::string, Tensor> parameters() const;
  void set_parameters(const std::map<std::string, Tensor>& values);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace synth::rnn
