// Post-training on a tiny network (1 thread, seconds): the loss of the writer's lines falls, the
// early stop keeps the best held-out parameters, the style file writes through the engine, a style
// of another base network and bad samples are refused.
#include "synth/rnn/adapt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "synth/corpus/corpus.h"
#include "synth/rnn/rehearsal.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/style_file.h"
#include "synth/rnn/tests/synthetic.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

const std::vector<std::string> kTexts = {"abc cab", "bca ab", "cab bac", "ab ca", "bac cba"};

std::string tiny_model(const std::string& dir, uint64_t seed) {
  ModelInfo info;
  info.sizes = {12, 2, 2, 3};
  info.alphabet = " abc";
  info.norm.mean = {0.3f, 0.0f};
  info.norm.std = {0.4f, 0.4f};
  ModelFile file = initial_model(info, seed);
  // A fast-moving attention, so the random network still finishes its lines when sampled.
  for (int j = 0; j < 2; ++j) file.tensors.at("p/win_b").data[size_t(4 + j)] = -1.0f;
  const std::string path = dir + "/base-" + std::to_string(seed) + ".psrnn";
  save_model_file(file, path);
  return path;
}

// The synthetic writer (tests/synthetic.h) in millimetres, x-height 2.5 mm as the corpus.
std::vector<StyleSample> samples(const std::vector<std::string>& texts, uint64_t seed) {
  std::vector<StyleSample> out;
  for (size_t i = 0; i < texts.size(); ++i) {
    corpus::Record r;
    r.text = texts[i];
    r.points = testing::synthetic_points(texts[i], seed + i);
    StyleSample s;
    s.text = texts[i];
    s.ink = corpus::ink_from_record(r);
    s.x_height = 2.5;
    s.label = "line " + std::to_string(i);
    out.push_back(s);
  }
  return out;
}

AdaptOptions tiny_options(const std::string& dir, const std::string& model) {
  AdaptOptions o;
  o.model_path = model;
  o.style = "tiny";
  o.output = dir + "/tiny.psstyle";
  o.steps = 40;
  o.learning_rate = 1e-2;
  o.validate_every = 4;
  o.patience = 100;
  o.threads = 1;
  o.trainable = Trainable::all;
  return o;
}

TEST(Adapt, LowersTheLossOfTheWritersLines) {
  const std::string dir = testing::temp_dir("adapt-lower");
  const AdaptOptions o = tiny_options(dir, tiny_model(dir, 3));
  int calls = 0;
  const AdaptResult r = adapt_style(o, samples(kTexts, 1), [&](const AdaptProgress& p) {
    ++calls;
    EXPECT_EQ(p.step, calls);
  });
  EXPECT_EQ(calls, 40);
  EXPECT_TRUE(r.saved);
  EXPECT_EQ(r.train_lines, 4u);
  EXPECT_EQ(r.heldout_lines, 1u);
  EXPECT_LT(r.train_after, r.train_before - 0.5) << r.train_before << " -> " << r.train_after;
  // The held-out line is the same writer: it improves too, and the file keeps that best.
  EXPECT_LT(r.heldout_after, r.heldout_before);
  EXPECT_GT(r.best_step, 0);
  EXPECT_TRUE(std::filesystem::exists(o.output));
}

TEST(Adapt, TrainsOnlyTheChosenPart) {
  const std::string dir = testing::temp_dir("adapt-part");
  const std::string model = tiny_model(dir, 3);
  AdaptOptions o = tiny_options(dir, model);
  o.trainable = Trainable::top;
  o.steps = 8;
  o.heldout = 0;
  const AdaptResult r = adapt_style(o, samples(kTexts, 1));
  const ModelFile base = load_model_file(model);
  const StyleFile style = load_style_file(o.output, base);
  std::vector<std::string> names;
  for (const auto& [name, t] : style.parameters) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"l2_b_hh", "l2_b_ih", "l2_w_hh", "l2_w_ih", "out_b",
                                             "out_w"}));
  EXPECT_NE(style.parameters.at("out_w").data, base.tensors.at("p/out_w").data);
  EXPECT_EQ(r.steps, 8);
}

TEST(Adapt, EarlyStopKeepsTheBestHeldOutParameters) {
  const std::string dir = testing::temp_dir("adapt-early");
  const std::string model = tiny_model(dir, 5);
  AdaptOptions o = tiny_options(dir, model);
  // A learning rate far too high: the held-out loss soon gets worse, and patience ends the run.
  o.learning_rate = 0.3;
  o.steps = 200;
  o.validate_every = 2;
  o.patience = 3;
  std::vector<double> evaluated;
  const AdaptResult r = adapt_style(o, samples(kTexts, 1), [&](const AdaptProgress& p) {
    if (p.evaluated) evaluated.push_back(p.heldout_loss);
  });
  EXPECT_TRUE(r.stopped_early);
  EXPECT_LT(r.steps, 200);
  ASSERT_FALSE(evaluated.empty());
  double best = r.heldout_before;
  for (double v : evaluated) best = std::min(best, v);
  EXPECT_DOUBLE_EQ(r.heldout_after, best);
  // The file holds the parameters of that best step (or none, if the base stayed best): its
  // held-out loss is the one reported.
  const ModelFile base = load_model_file(model);
  const ModelFile adapted = apply_style(base, load_style_file(o.output, base));
  const ModelInfo info = info_from_json(base.header, model);
  ASSERT_EQ(r.heldout_samples.size(), 1u);
  const StyleSample held = samples(kTexts, 1).at(r.heldout_samples[0]);
  const double loss =
      torch_loss(adapted, {encode(sample_line(held, model_resampling(base)), info)});
  EXPECT_NEAR(loss, r.heldout_after, 1e-4);
}

TEST(Adapt, StyleFileWritesThroughTheEngineByPathAndByName) {
  const std::string dir = testing::temp_dir("adapt-engine");
  const std::string model = tiny_model(dir, 3);
  AdaptOptions o = tiny_options(dir, model);
  o.output = "";  // the default place: data_dir()/models/styles/tiny.psstyle
  const char* old = std::getenv("PENSCRIPT_DATA");
  const std::string old_data = old ? old : "";
  setenv("PENSCRIPT_DATA", dir.c_str(), 1);
  const AdaptResult r = adapt_style(o, samples(kTexts, 1));
  EXPECT_EQ(r.path, dir + "/models/styles/tiny.psstyle");
  auto engine = make_rnn_engine(model, 1);
  Options opt;
  opt.style = "tiny";
  const auto by_name = engine->write_lines({"abc", "ba"}, opt);
  opt.style = r.path;
  const auto by_path = engine->write_lines({"abc", "ba"}, opt);
  opt.style = "none";
  const auto plain = engine->write_lines({"abc", "ba"}, opt);
  if (old)
    setenv("PENSCRIPT_DATA", old_data.c_str(), 1);
  else
    unsetenv("PENSCRIPT_DATA");
  ASSERT_EQ(by_name.size(), 2u);
  ASSERT_FALSE(by_name[0].strokes.empty());
  EXPECT_EQ(by_name[0].strokes[0][0].x, by_path[0].strokes[0][0].x);
  EXPECT_EQ(ink::point_count(by_name[1]), ink::point_count(by_path[1]));
  // The adapted network (and its priming) writes differently from the base with the same seed.
  EXPECT_TRUE(ink::point_count(plain[0]) != ink::point_count(by_name[0]) ||
              plain[0].strokes[0][1].x != by_name[0].strokes[0][1].x);
}

TEST(Adapt, AStyleOfAnotherBaseNetworkIsRefused) {
  const std::string dir = testing::temp_dir("adapt-other");
  AdaptOptions o = tiny_options(dir, tiny_model(dir, 3));
  o.steps = 2;
  adapt_style(o, samples(kTexts, 1));
  auto other = make_rnn_engine(tiny_model(dir, 4), 1);  // same sizes, other weights
  Options opt;
  opt.style = o.output;
  try {
    other->write_lines({"abc"}, opt);
    FAIL() << "a style of another network was used";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("another network"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("penscript adapt --style tiny"), std::string::npos);
  }
}

TEST(Adapt, BadSamplesAreRefusedBeforeTraining) {
  const std::string dir = testing::temp_dir("adapt-bad");
  const AdaptOptions o = tiny_options(dir, tiny_model(dir, 3));
  auto refused = [&](std::vector<StyleSample> s, const std::string& expected) {
    try {
      adapt_style(o, s);
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const SampleError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(o.output)) << expected;
  };
  auto base = samples(kTexts, 1);
  auto s = base;
  s[2].ink.strokes.clear();
  refused(s, "line 2: the ink is empty");
  s = base;
  s[1].text = "  ";
  refused(s, "line 1: no text");
  s = base;
  s[0].text = "abz cab";
  refused(s, "characters the network does not know: z");
  s = base;
  s[3].text = "abc abc abc abc abc abc abc abc abc abc abc";  // far more text than ink
  refused(s, "too little ink for its text");
  s = base;
  s[4].ink.strokes[0][0].x = std::nan("");
  refused(s, "not a finite number");
  // Too few lines for a held-out one and a training one.
  try {
    adapt_style(o, {base[0]});
    ADD_FAILURE() << "one sample was accepted with one held out";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 samples"), std::string::npos) << e.what();
  }
}

TEST(Adapt, CancelledBeforeAnyImprovementWritesNothing) {
  const std::string dir = testing::temp_dir("adapt-cancel");
  const AdaptOptions o = tiny_options(dir, tiny_model(dir, 3));
  std::atomic<bool> cancel{true};
  const AdaptResult r = adapt_style(o, samples(kTexts, 1), {}, &cancel);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.saved);
  EXPECT_EQ(r.steps, 0);
  EXPECT_FALSE(std::filesystem::exists(o.output));
  // Cancelled after the held-out loss improved: the best so far is kept.
  std::atomic<bool> later{false};
  const AdaptResult kept = adapt_style(
      o, samples(kTexts, 1),
      [&](const AdaptProgress& p) {
        if (p.best_step > 0) later = true;
      },
      &later);
  EXPECT_TRUE(kept.cancelled);
  EXPECT_TRUE(kept.saved);
  EXPECT_LT(kept.steps, o.steps);
  EXPECT_GT(kept.best_step, 0);
  EXPECT_TRUE(std::filesystem::exists(o.output));
}

TEST(Adapt, L2SpIsZeroAtThePretrainedWeightsAndHoldsThemBack) {
  const std::string dir = testing::temp_dir("adapt-l2sp");
  const ModelFile base = load_model_file(tiny_model(dir, 3));
  const ModelInfo info = info_from_json(base.header, "tiny");
  std::vector<Example> batch;
  for (const StyleSample& s : samples(kTexts, 1))
    batch.push_back(encode(sample_line(s, model_resampling(base)), info));
  const std::vector<std::string> names = {"out_w", "out_b"};
  auto moved = [&](double lambda) {
    FineTuner tuner(base, names, 1e-2, 3.0, 1);
    tuner.anchor(lambda);
    EXPECT_EQ(tuner.anchor_distance(), 0.0);  // at the pretrained weights
    for (int i = 0; i < 10; ++i) tuner.step(batch);
    return tuner.anchor_distance();
  };
  const double free = moved(0), pulled = moved(10);
  EXPECT_GT(free, 0);
  EXPECT_GT(pulled, 0);
  // A strong pull keeps the weights much nearer the pretrained ones.
  EXPECT_LT(pulled, 0.5 * free) << free << " vs " << pulled;
  FineTuner tuner(base, names, 1e-2, 3.0, 1);
  EXPECT_THROW(tuner.anchor(-1), std::invalid_argument);
}

// The ink's coordinates in order, to compare two lines exactly.
std::vector<double> coordinates(const ink::Ink& ink) {
  std::vector<double> out;
  for (const ink::Stroke& s : ink.strokes) {
    out.push_back(double(s.size()));
    for (const ink::Point& p : s) out.insert(out.end(), {p.x, p.y});
  }
  return out;
}

TEST(Adapt, RehearsalLinesAreOtherHandsOfTheShippedFonts) {
  const std::vector<StyleSample> a = rehearsal_samples(6, 7, {"abc"});
  ASSERT_EQ(a.size(), 6u);
  std::set<std::string> labels;
  for (const StyleSample& s : a) {
    EXPECT_FALSE(s.text.empty());
    EXPECT_LE(s.text.size(), 40u);
    EXPECT_FALSE(s.ink.strokes.empty()) << s.label;
    EXPECT_DOUBLE_EQ(s.x_height, 2.5);
    labels.insert(s.label);
  }
  EXPECT_GT(labels.size(), 1u);
  // Deterministic from the seed; another seed, other lines.
  const std::vector<StyleSample> again = rehearsal_samples(6, 7, {"abc"});
  const std::vector<StyleSample> other = rehearsal_samples(6, 8, {"abc"});
  size_t same = 0, differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    same += a[i].text == again[i].text && coordinates(a[i].ink) == coordinates(again[i].ink);
    differ += a[i].text != other[i].text || coordinates(a[i].ink) != coordinates(other[i].ink);
  }
  EXPECT_EQ(same, a.size());
  EXPECT_GT(differ, 0u);
  // Texts the network cannot write give way to the fallback texts.
  for (const StyleSample& s : rehearsal_samples(4, 7, {"ab ca", "cab"}, " abc"))
    EXPECT_EQ(s.text.find_first_not_of(" abc"), std::string::npos) << s.text;
  EXPECT_TRUE(rehearsal_samples(0, 7, {}).empty());
}

TEST(Adapt, RehearsalLinesJoinEveryBatchAndAreMeasured) {
  const std::string dir = testing::temp_dir("adapt-rehearsal");
  AdaptOptions o = tiny_options(dir, tiny_model(dir, 3));
  o.steps = 6;
  o.validate_every = 2;
  o.rehearsal = 3;
  std::vector<size_t> sizes;
  size_t measured = 0;
  const AdaptResult r = adapt_style(o, samples(kTexts, 1), [&](const AdaptProgress& p) {
    sizes.push_back(p.batch_lines);
    if (p.evaluated && std::isfinite(p.rehearsal_loss) && p.rehearsal_loss != 0) ++measured;
  });
  EXPECT_EQ(sizes, std::vector<size_t>(6, 4 + 3));  // 4 training lines + 3 rehearsal lines
  EXPECT_EQ(measured, 3u);
  EXPECT_TRUE(std::isfinite(r.rehearsal_before));
  EXPECT_NE(r.rehearsal_before, 0);
  const StyleFile style = load_style_file(o.output, load_model_file(o.model_path));
  EXPECT_EQ(style.record.at("rehearsal").get<size_t>(), 3u);
  // Without rehearsal, the batch is the training lines only.
  o.rehearsal = 0;
  sizes.clear();
  adapt_style(o, samples(kTexts, 1),
              [&](const AdaptProgress& p) { sizes.push_back(p.batch_lines); });
  EXPECT_EQ(sizes, std::vector<size_t>(6, 4));
}

}  // namespace
}  // namespace synth::rnn
