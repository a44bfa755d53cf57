#include "synth/rnn/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "synth/rnn/tests/synthetic.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

ModelInfo tiny_info() {
  ModelInfo info;
  info.sizes = {16, 2, 3, 4};
  info.alphabet = " abc";
  info.norm.mean = {0.3f, 0.0f};
  info.norm.std = {0.5f, 0.7f};
  return info;
}

TEST(Sampler, MatchesLibtorchForwardPass) {
  const ModelInfo info = tiny_info();
  ModelFile model = initial_model(info, 7);
  // Larger weights than the initialisation, so the window and mixtures are far from neutral.
  for (auto& [name, t] : model.tensors)
    for (float& v : t.data) v *= 2.5f;
  const Line line = testing::synthetic_lines({"abc ab"}, 2).at(0);
  const Example ex = encode(line, info);
  const auto expected = torch_outputs(model, ex);
  const auto actual = Sampler(model, "<tiny>").outputs(ex);
  ASSERT_EQ(expected.size(), actual.size());
  double worst = 0;
  for (size_t t = 0; t < expected.size(); ++t) {
    ASSERT_EQ(expected[t].size(), actual[t].size());
    for (size_t j = 0; j < expected[t].size(); ++j)
      worst = std::max(worst, double(std::fabs(expected[t][j] - actual[t][j])));
  }
  EXPECT_LT(worst, 1e-4);
}

// Sizes where Eigen's products take their blocked paths (the tiny model's are coefficient-wise),
// and three layers, where layer 3's input is two slices of the state.
TEST(Sampler, MatchesLibtorchWithThreeLayersAndLargerSizes) {
  ModelInfo info = tiny_info();
  info.sizes = {48, 3, 5, 6};
  ModelFile model = initial_model(info, 9);
  for (auto& [name, t] : model.tensors)
    for (float& v : t.data) v *= 2.0f;
  const Example ex = encode(testing::synthetic_lines({"cab bac"}, 4).at(0), info);
  const auto expected = torch_outputs(model, ex);
  const auto actual = Sampler(model, "<three layers>").outputs(ex);
  ASSERT_EQ(expected.size(), actual.size());
  double worst = 0;
  for (size_t t = 0; t < expected.size(); ++t)
    for (size_t j = 0; j < expected[t].size(); ++j)
      worst = std::max(worst, double(std::fabs(expected[t][j] - actual[t][j])));
  EXPECT_LT(worst, 1e-4);
}

TEST(Sampler, SavedAndLoadedModelGivesIdenticalOutputs) {
  const ModelInfo info = tiny_info();
  const ModelFile model = initial_model(info, 3);
  const std::string path = testing::temp_dir("saveload") + "/m.psrnn";
  save_model_file(model, path);
  const ModelFile loaded = load_model_file(path);
  const Example ex = encode(testing::synthetic_lines({"cab"}, 1).at(0), info);
  EXPECT_EQ(Sampler(model, "a").outputs(ex), Sampler(loaded, path).outputs(ex));
  EXPECT_EQ(torch_outputs(model, ex), torch_outputs(loaded, ex));
}

TEST(Sampler, SameSeedSameInkOtherSeedOtherInk) {
  const Sampler sampler(initial_model(tiny_info(), 1), "<tiny>");
  SampleOptions o;
  o.seed = 42;
  const auto a = sampler.sample({"abc", "cab a"}, o);
  const auto b = sampler.sample({"abc", "cab a"}, o);
  ASSERT_EQ(a.size(), 2u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].offsets, b[i].offsets);
  o.seed = 43;
  const auto c = sampler.sample({"abc", "cab a"}, o);
  EXPECT_NE(a[0].offsets, c[0].offsets);
  // A line's ink does not depend on the batch it was sampled in.
  o.seed = 42;
  const auto alone = sampler.sample({"cab a"}, o, nullptr, {1});
  EXPECT_EQ(alone[0].offsets, a[1].offsets);
}

// A network of the shipped model's sizes: a line's ink must not depend on its batch-mates or the
// number of threads (a matrix-matrix product over one column rounds differently from one over
// several, which is why the sampler computes each line on its own).
TEST(Sampler, LineIsTheSameAloneInABatchAndOnAnyNumberOfThreads) {
  ModelInfo info = tiny_info();
  info.sizes = {200, 2, 10, 20};
  ModelFile model = initial_model(info, 2);
  for (int j = 0; j < 10; ++j) model.tensors.at("p/win_b").data[size_t(20 + j)] = -1.0f;
  const Sampler sampler(model, "<200 x 2>");
  SampleOptions o;
  o.seed = 5;
  const std::vector<std::string> texts = {"abc", "cab a", "b", "ccba"};
  const auto together = sampler.sample(texts, o);
  o.threads = 3;
  const auto threaded = sampler.sample(texts, o);
  o.threads = 1;
  for (size_t i = 0; i < texts.size(); ++i) {
    ASSERT_FALSE(together[i].offsets.empty());
    EXPECT_EQ(threaded[i].offsets, together[i].offsets) << i;
    EXPECT_EQ(sampler.sample({texts[i]}, o, nullptr, {i})[0].offsets, together[i].offsets) << i;
  }
  o.threads = 0;
  EXPECT_THROW(sampler.sample(texts, o), std::invalid_argument);
}

// Attention that moves about one character per point: every line ends by itself, after the
// attention has passed its last character, so longer texts take more points.
TEST(Sampler, LineEndsWhenTheAttentionPassesTheLastCharacter) {
  ModelFile model = initial_model(tiny_info(), 11);
  for (int j = 0; j < 3; ++j) model.tensors.at("p/win_b").data[size_t(6 + j)] = -1.0f;
  const Sampler sampler(model, "<fast attention>");
  const auto out = sampler.sample({"a", "abcabcabcabc"}, {});
  for (const auto& l : out) {
    EXPECT_FALSE(l.runaway);
    EXPECT_EQ(l.retries, 0);
    ASSERT_FALSE(l.offsets.empty());
    EXPECT_EQ(l.offsets.back()[2], 1.0f);  // the pen lifts at the end
  }
  EXPECT_GT(out[1].offsets.size(), out[0].offsets.size());
}

// A network that lifts the pen every other point and reads fast: lines often end with the pen
// put down for a letter after the last one. That stroke is dropped after a final letter and kept
// after a final '.', and nothing before it changes.
TEST(Sampler, StrokeBegunPastTheEndIsDroppedAfterALetter) {
  ModelInfo info = tiny_info();
  info.alphabet = " abc.";
  ModelFile model = initial_model(info, 11);
  for (int j = 0; j < 3; ++j) model.tensors.at("p/win_b").data[size_t(6 + j)] = -1.0f;
  model.tensors.at("p/out_b").data[0] = 0;  // eos probability about one half
  const Sampler sampler(model, "<lifting>");
  SampleOptions keep, trim;
  keep.trailing_stroke_share = std::numeric_limits<double>::infinity();
  int trimmed = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    keep.seed = trim.seed = seed;
    const auto all = sampler.sample({"abcab", "abca."}, keep);
    const auto cut = sampler.sample({"abcab", "abca."}, trim);
    ASSERT_LE(cut[0].offsets.size(), all[0].offsets.size());
    ASSERT_FALSE(cut[0].offsets.empty());
    EXPECT_EQ(cut[0].offsets.back()[2], 1.0f);
    for (size_t t = 0; t + 1 < cut[0].offsets.size(); ++t)
      ASSERT_EQ(cut[0].offsets[t], all[0].offsets[t]) << "seed " << seed << " point " << t;
    if (cut[0].offsets.size() < all[0].offsets.size()) {
      ++trimmed;
      // What went is one stroke: it began with the pen up, after the kept ink's last lift.
      EXPECT_EQ(all[0].offsets[cut[0].offsets.size() - 1][2], 1.0f);
    }
    EXPECT_EQ(cut[1].offsets, all[1].offsets) << "seed " << seed;  // a final '.' is kept
  }
  EXPECT_GT(trimmed, 0);
}

TEST(Sampler, RefusesUnknownCharactersBeforeWork) {
  const Sampler sampler(initial_model(tiny_info(), 1), "<tiny>");
  EXPECT_THROW(sampler.sample({"abc", "abz"}, {}), std::invalid_argument);
  EXPECT_EQ(unknown_characters(sampler.info().alphabet, "zabqz\t"), "zq\t");
}

TEST(Sampler, RunawayGuardRetriesWithHigherBiasAndStops) {
  ModelFile model = initial_model(tiny_info(), 1);
  // Attention that never moves: kappa grows by exp(-30) per point, so the line never ends.
  Tensor& win_b = model.tensors.at("p/win_b");
  for (int j = 0; j < 3; ++j) win_b.data[size_t(6 + j)] = -30.0f;
  const Sampler sampler(model, "<looping>");
  SampleOptions o;
  o.max_points_per_char = 10;
  o.max_points_on_one_char = 1000;
  o.max_retries = 2;
  const auto out = sampler.sample({"abc"}, o);
  EXPECT_TRUE(out[0].runaway);
  EXPECT_EQ(out[0].retries, 2);
  EXPECT_DOUBLE_EQ(out[0].bias, o.bias + 2 * o.retry_bias_step);
  EXPECT_LE(out[0].offsets.size(), size_t(10 * 3 + 10));
  // And the stuck-attention rule alone also stops it.
  o.max_points_per_char = 1000;
  o.max_points_on_one_char = 25;
  const auto stuck = sampler.sample({"abc"}, o);
  EXPECT_TRUE(stuck[0].runaway);
  EXPECT_LE(stuck[0].offsets.size(), 27u);
}

// What the network writes while its attention is still on the priming line is not the line's ink:
// with an attention that never moves, a primed line has nothing of its own (the guard stops it),
// where it used to be the priming text written again.
TEST(Sampler, InkBeforeTheAttentionReachesTheTextIsNotTheLine) {
  ModelFile model = initial_model(tiny_info(), 1);
  Tensor& win_b = model.tensors.at("p/win_b");
  for (int j = 0; j < 3; ++j) win_b.data[size_t(6 + j)] = -30.0f;
  const Sampler sampler(model, "<looping>");
  Priming p;
  p.line = testing::synthetic_lines({"ba"}, 9).at(0);
  SampleOptions o;
  o.max_points_per_char = 10;
  o.max_retries = 0;
  const auto primed = sampler.sample({"abc"}, o, &p);
  EXPECT_TRUE(primed[0].runaway);
  ASSERT_EQ(primed[0].offsets.size(), 1u);
  EXPECT_EQ(primed[0].offsets[0][2], 1.0f);
  // Unprimed, the same network writes (runaway) ink of its own.
  EXPECT_GT(sampler.sample({"abc"}, o)[0].offsets.size(), 10u);
}

// A network that scribbles: huge variances and the pen never lifts, so pen-down jumps of over 4
// x-heights come at once. The guard must catch it and the higher bias of a retry (variances shrink
// by exp(-bias)) must give a line that is not a scribble.
TEST(Sampler, RunawayGuardRetryWithHigherBiasGivesAUsableLine) {
  const ModelInfo info = tiny_info();
  ModelFile model = initial_model(info, 1);
  for (float& v : model.tensors.at("p/out_w").data) v = 0;  // outputs are the biases alone
  std::vector<float>& out_b = model.tensors.at("p/out_b").data;
  const size_t m = 4;
  std::fill(out_b.begin(), out_b.end(), 0.0f);
  out_b[0] = -20;                                              // pen down
  for (size_t j = 0; j < m; ++j) out_b[1 + 3 * m + j] = 2.5f;  // log sigma x
  for (size_t j = 0; j < m; ++j) out_b[1 + 4 * m + j] = 2.5f;  // log sigma y
  for (int j = 0; j < 3; ++j) model.tensors.at("p/win_b").data[size_t(6 + j)] = -1.0f;
  const Sampler sampler(model, "<scribbler>");
  SampleOptions o;
  o.bias = 0;
  o.max_retries = 4;
  const auto out = sampler.sample({"abcab", "cc"}, o);
  for (const auto& l : out) {
    EXPECT_FALSE(l.runaway);
    EXPECT_GE(l.retries, 1);
    EXPECT_DOUBLE_EQ(l.bias, l.retries * o.retry_bias_step);
    for (size_t t = 1; t < l.offsets.size(); ++t)
      EXPECT_LE(std::hypot(l.offsets[t][0], l.offsets[t][1]), 4.0f);
  }
  // Without retries the same line is reported as a runaway, cut short, never as good ink.
  o.max_retries = 0;
  const auto raw = sampler.sample({"abcab"}, o);
  EXPECT_TRUE(raw[0].runaway);
  EXPECT_EQ(raw[0].retries, 0);
}

TEST(Sampler, PrimingIsReadBeforeWriting) {
  const Sampler sampler(initial_model(tiny_info(), 5), "<tiny>");
  Priming p;
  p.line = testing::synthetic_lines({"ba"}, 9).at(0);
  SampleOptions o;
  const auto plain = sampler.sample({"abc"}, o);
  const auto primed = sampler.sample({"abc"}, o, &p);
  EXPECT_NE(plain[0].offsets, primed[0].offsets);
  p.line.text = "bz";
  EXPECT_THROW(sampler.sample({"abc"}, o, &p), std::invalid_argument);
}

}  // namespace
}  // namespace synth::rnn
