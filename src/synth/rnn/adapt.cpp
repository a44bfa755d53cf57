// Post-training on a writer's lines (adapt.h). The torch work is FineTuner (trainer.cpp); this file
// turns samples into training lines, splits off the held-out ones, jitters, stops early and writes
// the style file. Part of penscript_rnn_torch: the checks on the lines are in style_sample.cpp and
// the options in adapt_options.cpp, which need no libtorch.
#include "synth/rnn/adapt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "synth/rnn/dataset.h"
#include "synth/rnn/rehearsal.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/style.h"
#include "synth/rnn/style_file.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

using Clock = std::chrono::steady_clock;
using Points = std::vector<std::array<float, 3>>;

// Rehearsal lines that never train, for measuring what post-training does to other hands.
constexpr size_t kRehearsalGuard = 4;

std::string name_of(const StyleSample& s, size_t index) {
  return s.label.empty() ? "sample " + std::to_string(index + 1) : s.label;
}

// Light augmentation, drawn anew each step: a slant (shear) of up to ±4°, horizontal and vertical
// scale of ±6 %, and the resampling spacing ±15 % (the point density is the network's speed).
// Small enough that the jittered line is still the writer's; it keeps the few lines from being
// learnt point by point.
Line jittered(const std::string& text, const Points& points, double spacing, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double shear = std::tan(4.0 * M_PI / 180) * u(rng);
  const double sx = 1 + 0.06 * u(rng), sy = 1 + 0.06 * u(rng);
  PrepareOptions prep;
  prep.x_height_mm = 1;
  prep.spacing = spacing * (1 + 0.15 * u(rng));
  Points moved = points;
  for (auto& p : moved) {
    p[0] = float(sx * (p[0] - shear * p[1]));  // y is down: up-strokes lean right for shear > 0
    p[1] = float(sy * p[1]);
  }
  return prepare_line(text, moved, prep);
}

std::vector<std::string> trainable_names(Trainable t, const ModelInfo& info) {
  if (t == Trainable::style) return {kStyleParameter};
  std::vector<std::string> names;
  const std::string top = "l" + std::to_string(info.sizes.layers) + "_";
  for (const auto& [name, shape] : parameter_shapes(info)) {
    const bool output = name.rfind("out_", 0) == 0;
    // With one layer, "top" is the first layer (the window, which aligns with the text, stays).
    const bool last_lstm = name.rfind(top, 0) == 0;
    if (t == Trainable::all || output || (t == Trainable::top && last_lstm)) names.push_back(name);
  }
  return names;
}

}  // namespace

AdaptResult adapt_style(const AdaptOptions& options, const std::vector<StyleSample>& samples,
                        const std::function<void(const AdaptProgress&)>& progress,
                        const std::atomic<bool>* cancel) {
  const auto started = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  check_style_name(options.style);
  if (options.steps < 0 || !(options.learning_rate > 0) || options.validate_every < 1 ||
      options.patience < 1)
    throw std::invalid_argument(
        "steps >= 0, a positive learning rate, validate-every >= 1 and "
        "patience >= 1, please");
  if (samples.size() < options.heldout + 1)
    throw std::invalid_argument("need at least " + std::to_string(options.heldout + 1) +
                                " samples (" + std::to_string(options.heldout) +
                                " held out for early stopping), have " +
                                std::to_string(samples.size()));
  const std::string model_path =
      options.model_path.empty() ? default_model_path() : options.model_path;
  if (!std::filesystem::exists(model_path))
    throw ModelError("the base network " + model_path + " is missing");
  const ModelFile base = load_model_file(model_path);
  if (base.header.value("kind", "model") == "style")
    throw ModelError(model_path + " is a style, not a network");
  const ModelInfo info = info_from_json(base.header, model_path);
  check_parameters(base, info, model_path);
  const Resampling resampling = model_resampling(base);
  for (size_t i = 0; i < samples.size(); ++i)
    check_sample(samples[i], info, resampling, name_of(samples[i], i));

  // The split: held-out lines chosen by the seed, never trained on.
  std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + 7);
  std::vector<size_t> order(samples.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  std::vector<size_t> held(order.begin(), order.begin() + std::ptrdiff_t(options.heldout));
  std::vector<size_t> train(order.begin() + std::ptrdiff_t(options.heldout), order.end());
  std::sort(held.begin(), held.end());
  std::sort(train.begin(), train.end());

  std::vector<NetworkPoints> points(samples.size());
  std::vector<Example> train_clean, held_clean;
  for (size_t i = 0; i < samples.size(); ++i) points[i] = sample_points(samples[i], resampling);
  for (size_t i : train) train_clean.push_back(encode(sample_line(samples[i], resampling), info));
  for (size_t i : held) held_clean.push_back(encode(sample_line(samples[i], resampling), info));

  // Rehearsal: a pool to draw each step's lines from, and a few more that never train, whose loss
  // says whether the network still writes pretraining-like text as well as it did.
  std::vector<Example> rehearsal_pool, rehearsal_guard;
  if (options.rehearsal > 0 && options.trainable != Trainable::style) {
    std::vector<std::string> texts;
    for (size_t i : train) texts.push_back(samples[i].text);
    const size_t pool = std::max<size_t>(32, 4 * options.rehearsal);
    std::vector<StyleSample> lines;
    try {
      lines = rehearsal_samples(pool + kRehearsalGuard, options.seed, texts, info.alphabet);
    } catch (const std::exception&) {
      // No stroke fonts in this data folder: post-training goes on without rehearsal (the style
      // file's record says rehearsal_lines 0) rather than failing the writer's run.
    }
    for (const StyleSample& s : lines) {
      if (!unknown_characters(info.alphabet, s.text).empty()) continue;
      const Line line = sample_line(s, resampling);
      PrepareOptions limits;
      if (!usable(line, limits)) continue;
      (rehearsal_guard.size() < kRehearsalGuard ? rehearsal_guard : rehearsal_pool)
          .push_back(encode(line, info));
    }
  }

  const std::vector<std::string> names = trainable_names(options.trainable, info);
  FineTuner tuner(base, names, options.learning_rate, options.clip_norm, options.threads);
  if (options.l2_sp > 0) tuner.anchor(options.l2_sp);

  AdaptResult result;
  result.train_lines = train.size();
  result.heldout_lines = held.size();
  result.heldout_samples = held;
  result.train_before = tuner.loss(train_clean);
  result.heldout_before = held.empty() ? 0 : tuner.loss(held_clean);
  result.rehearsal_before = rehearsal_guard.empty() ? 0 : tuner.loss(rehearsal_guard);
  const std::map<std::string, Tensor> pretrained = tuner.parameters();
  std::map<std::string, Tensor> best_params;  // empty: the pretrained parameters are the best
  double best = result.heldout_before;
  int best_step = 0, bad = 0, step = 0;
  while (step < options.steps) {
    if (cancel && cancel->load()) {
      result.cancelled = true;
      break;
    }
    if (seconds() > options.max_seconds) {
      result.stopped_early = true;
      break;
    }
    std::vector<Example> batch;
    if (!options.augment)
      batch = train_clean;
    else
      for (size_t i : train)
        batch.push_back(
            encode(jittered(samples[i].text, points[i].points, points[i].spacing, rng), info));
    for (size_t k = 0; k < options.rehearsal && !rehearsal_pool.empty(); ++k)
      batch.push_back(rehearsal_pool[rng() % rehearsal_pool.size()]);
    AdaptProgress p;
    p.batch_lines = batch.size();
    p.train_loss = tuner.step(batch);
    p.step = ++step;
    p.total = options.steps;
    if (!held.empty() && (step % options.validate_every == 0 || step == options.steps)) {
      p.evaluated = true;
      p.heldout_loss = tuner.loss(held_clean);
      if (!rehearsal_guard.empty()) p.rehearsal_loss = tuner.loss(rehearsal_guard);
      if (p.heldout_loss < best) {
        best = p.heldout_loss;
        best_step = step;
        best_params = tuner.parameters();
        bad = 0;
      } else {
        ++bad;
      }
    }
    p.best_heldout = best;
    p.best_step = best_step;
    p.seconds = seconds();
    if (progress) progress(p);
    if (!held.empty() && bad >= options.patience) {
      result.stopped_early = true;
      break;
    }
  }
  if (held.empty()) {  // nothing to stop on: the last parameters are the result
    best_params = tuner.parameters();
    best_step = step;
  }
  result.steps = step;
  result.best_step = best_step;
  tuner.set_parameters(best_step > 0 ? best_params : pretrained);
  result.train_after = tuner.loss(train_clean);
  result.rehearsal_after = rehearsal_guard.empty() ? 0 : tuner.loss(rehearsal_guard);
  result.heldout_after = held.empty() ? 0 : best;
  const size_t priming = priming_choice(samples, train);
  result.priming_text = samples[priming].text;
  result.seconds = seconds();

  // Cancelled before anything beat the pretrained network: nothing worth a file.
  if (result.cancelled && best_step == 0) return result;
  StyleFile style;
  style.name = options.style;
  style.base_fingerprint = model_fingerprint(base);
  style.priming.line = sample_line(samples[priming], resampling);
  style.parameters = best_params;  // empty when the pretrained network stayed the best
  if (options.trainable == Trainable::style) {
    // The vector goes in its own place; empty (the average writer) when zero stayed the best.
    auto vector = style.parameters.find(kStyleParameter);
    if (vector != style.parameters.end()) style.style_vector = vector->second.data;
    style.parameters.clear();
  }
  style.record = {{"base_model", model_path},
                  {"samples", samples.size()},
                  {"train_lines", train.size()},
                  {"heldout_lines", held.size()},
                  {"trainable", trainable_name(options.trainable)},
                  {"learning_rate", options.learning_rate},
                  {"l2_sp", options.l2_sp},
                  {"rehearsal", rehearsal_pool.empty() ? 0 : options.rehearsal},
                  {"rehearsal_before", result.rehearsal_before},
                  {"rehearsal_after", result.rehearsal_after},
                  {"steps", step},
                  {"best_step", best_step},
                  {"augment", options.augment},
                  {"seed", options.seed},
                  {"train_before", result.train_before},
                  {"train_after", result.train_after},
                  {"heldout_before", result.heldout_before},
                  {"heldout_after", result.heldout_after},
                  {"seconds", result.seconds}};
  result.path = options.output.empty() ? style_file_path(options.style) : options.output;
  std::filesystem::create_directories(std::filesystem::absolute(result.path).parent_path());
  save_style_file(style, result.path);
  result.saved = true;
  return result;
}

}  // namespace synth::rnn
