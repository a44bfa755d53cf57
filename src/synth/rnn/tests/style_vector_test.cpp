// The per-writer style vector (layout.h Sizes::style): files with and without it, the warm start
// that widens a network without style inputs (the same function), training that tells two
// writers apart, the sampler reading a vector, and adapt's style-only fit.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "synth/corpus/corpus.h"
#include "synth/rnn/adapt.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/sampler.h"
#include "synth/rnn/style_file.h"
#include "synth/rnn/style_inputs.h"
#include "synth/rnn/tests/synthetic.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

const std::vector<std::string> kTexts = {"abc", "cab a", "bca", "ab ba"};

ModelInfo tiny_info(int style) {
  ModelInfo info;
  info.sizes = {12, 2, 2, 3, style};
  info.alphabet = " abc";
  info.norm.mean = {0.3f, 0.0f};
  info.norm.std = {0.5f, 0.7f};
  return info;
}

// A random network with weights large enough that the window and mixtures are far from neutral.
ModelFile strong_model(int style) {
  ModelFile model = initial_model(tiny_info(style), 7);
  for (auto& [name, t] : model.tensors)
    for (float& v : t.data) v *= 2.5f;
  return model;
}

// The synthetic writer leaning by `shear` (x moves by -shear * y; y is down, so > 0 leans right).
std::vector<std::array<float, 3>> slanted_points(const std::string& text, uint64_t seed,
                                                 float shear) {
  auto points = testing::synthetic_points(text, seed);
  for (auto& p : points) p[0] -= shear * p[1];
  return points;
}

std::vector<Line> writer_lines(int writer, float shear, uint64_t seed) {
  PrepareOptions prep;
  prep.spacing = 0.01;
  std::vector<Line> lines;
  for (size_t i = 0; i < kTexts.size(); ++i) {
    lines.push_back(prepare_line(kTexts[i], slanted_points(kTexts[i], seed + i, shear), prep));
    lines.back().writer = writer;
  }
  return lines;
}

double worst_difference(const std::vector<std::vector<float>>& a,
                        const std::vector<std::vector<float>>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t t = 0; t < a.size() && t < b.size(); ++t)
    for (size_t j = 0; j < a[t].size(); ++j)
      worst = std::max(worst, double(std::fabs(a[t][j] - b[t][j])));
  return worst;
}

TEST(StyleVector, ModelFileRoundTripsWithAndWithoutStyle) {
  const std::string dir = testing::temp_dir("style-file");
  for (int style : {0, 3}) {
    ModelFile model = initial_model(tiny_info(style), 1);
    ModelInfo info = tiny_info(style);
    if (style > 0) {
      info.style_mean = {0.1f, -0.2f, 0.3f};
      info.style_std = {1.0f, 0.5f, 0.25f};
    }
    model.header = info_to_json(info);
    // A file without style inputs keeps the header it always had.
    EXPECT_EQ(model.header.contains("style"), style > 0);
    const std::string path = dir + "/m" + std::to_string(style) + ".psrnn";
    save_model_file(model, path);
    const ModelFile loaded = load_model_file(path);
    const ModelInfo back = info_from_json(loaded.header, path);
    EXPECT_EQ(back.sizes.style, style);
    EXPECT_EQ(back.style_mean, info.style_mean);
    EXPECT_EQ(back.style_std, info.style_std);
    EXPECT_NO_THROW(check_parameters(loaded, back, path));
    EXPECT_EQ(loaded.tensors.at("p/l1_w_ih").shape, (std::vector<int64_t>{48, 3 + 4 + style}));
    EXPECT_EQ(loaded.tensors.at("p/l2_w_ih").shape, (std::vector<int64_t>{48, 3 + 12 + 4 + style}));
  }
  // A distribution of the wrong length is refused by name.
  ModelInfo bad = tiny_info(3);
  bad.style_mean = {0.0f};
  bad.style_std = {1.0f};
  EXPECT_THROW(info_from_json(info_to_json(bad), "bad"), ModelError);
}

TEST(StyleVector, WideningWithZeroColumnsKeepsTheFunction) {
  const ModelFile old = strong_model(0);
  const ModelFile wide = with_style_inputs(old, 4);
  const ModelInfo info = info_from_json(wide.header, "<wide>");
  EXPECT_EQ(info.sizes.style, 4);
  EXPECT_THROW(with_style_inputs(wide, 4), ModelError);  // it has them already

  const Example ex = encode(testing::synthetic_lines({"abc ab"}, 2).at(0), tiny_info(0));
  const std::vector<float> someone = {0.9f, -1.3f, 2.0f, 0.4f};
  // The sampler: exactly the old outputs, whatever style vector it reads.
  const auto before = Sampler(old, "<old>").outputs(ex);
  EXPECT_EQ(Sampler(wide, "<wide>").outputs(ex), before);
  EXPECT_EQ(Sampler(wide, "<wide>").outputs(ex, someone), before);
  // libtorch: the style cannot change anything through zero columns (exactly), and the widened
  // products, one more term of zeros each, round as the old ones to a float's last bits.
  const auto torch_zero = torch_outputs(wide, ex);
  EXPECT_EQ(torch_outputs(wide, ex, someone), torch_zero);
  EXPECT_LT(worst_difference(torch_zero, torch_outputs(old, ex)), 1e-5);
}

TEST(StyleVector, WarmStartWidensANetworkWithoutStyleInputs) {
  const std::string dir = testing::temp_dir("style-warm");
  const std::string old_path = dir + "/old.psrnn";
  ModelFile old = strong_model(0);
  old.header["kind"] = "model";
  save_model_file(old, old_path);
  std::vector<Line> lines = writer_lines(1, 0.3f, 1);
  for (const Line& l : writer_lines(2, -0.3f, 9)) lines.push_back(l);

  TrainOptions o;
  o.model_path = dir + "/wide.psrnn";
  o.init_model_path = old_path;
  o.sizes.style = 4;
  o.batch = 4;
  o.steps = 1;
  o.learning_rate = 0;  // one step that changes nothing: the network as it was warm started
  o.validate_every = 0;
  train(o, lines, {});
  const ModelFile wide = load_model_file(o.model_path);
  const ModelFile expected = with_style_inputs(old, 4);
  for (const auto& [name, shape] : parameter_shapes(info_from_json(wide.header, "")))
    EXPECT_EQ(wide.tensors.at("p/" + name).data, expected.tensors.at("p/" + name).data) << name;
  // The table has a row per training writer, and the file says where the writers lie.
  EXPECT_EQ(wide.tensors.at("p/writer_styles").shape, (std::vector<int64_t>{2, 4}));
  EXPECT_EQ(wide.header.at("style_writers"), (std::vector<int>{1, 2}));
  EXPECT_EQ(info_from_json(wide.header, "").style_std.size(), 4u);

  // Another style size than the network's is refused; a fresh Adam state is in the checkpoint.
  o.sizes.style = 3;
  o.init_model_path = o.model_path;
  o.model_path = dir + "/other.psrnn";
  EXPECT_THROW(train(o, lines, {}), std::invalid_argument);
}

// A warm start that keeps its writers: the rows of the writers the corpus shares with it (by
// id) are the warm start's, a new writer's row is fresh; without the flag every row is fresh.
TEST(StyleVector, WarmStartKeepsTheWritersItHasWhenAsked) {
  const std::string dir = testing::temp_dir("style-keep");
  std::vector<Line> lines = writer_lines(1, 0.3f, 1);
  for (const Line& l : writer_lines(2, -0.3f, 9)) lines.push_back(l);
  TrainOptions o;
  o.model_path = dir + "/first.psrnn";
  o.sizes = tiny_info(4).sizes;
  o.batch = 4;
  o.steps = 3;
  o.learning_rate = 0.05;
  o.validate_every = 0;
  train(o, lines, {});
  const ModelFile first = load_model_file(o.model_path);
  const Tensor& before = first.tensors.at("p/writer_styles");  // rows of writers 1 and 2

  for (const Line& l : writer_lines(3, 0.0f, 17)) lines.push_back(l);  // a new writer
  TrainOptions warm = o;
  warm.init_model_path = o.model_path;
  warm.model_path = dir + "/kept.psrnn";
  warm.learning_rate = 0;  // the table as the warm start made it
  warm.steps = 1;
  warm.init_keeps_writers = true;
  train(warm, lines, {});
  const ModelFile kept = load_model_file(warm.model_path);
  ASSERT_EQ(kept.header.at("style_writers"), (std::vector<int>{1, 2, 3}));
  const Tensor& after = kept.tensors.at("p/writer_styles");
  ASSERT_EQ(after.shape, (std::vector<int64_t>{3, 4}));
  EXPECT_EQ(std::vector<float>(after.data.begin(), after.data.begin() + 8), before.data);

  warm.init_keeps_writers = false;
  warm.model_path = dir + "/fresh.psrnn";
  train(warm, lines, {});
  const Tensor fresh = load_model_file(warm.model_path).tensors.at("p/writer_styles");
  EXPECT_NE(std::vector<float>(fresh.data.begin(), fresh.data.begin() + 8), before.data);

  // A warm start without a table of writers cannot keep them: refused by name.
  ModelFile plain = strong_model(4);
  plain.header["kind"] = "model";
  save_model_file(plain, dir + "/plain.psrnn");
  warm.init_model_path = dir + "/plain.psrnn";
  warm.init_keeps_writers = true;
  warm.model_path = dir + "/never.psrnn";
  try {
    train(warm, lines, {});
    ADD_FAILURE() << "a warm start without writers' vectors was taken";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("plain.psrnn"), std::string::npos) << e.what();
  }
}

TEST(StyleVector, ResumeWithStyleMatchesUninterruptedRun) {
  std::vector<Line> lines = writer_lines(1, 0.3f, 1);
  for (const Line& l : writer_lines(2, -0.3f, 9)) lines.push_back(l);
  auto options = [](const std::string& dir) {
    TrainOptions o;
    o.model_path = dir + "/model.psrnn";
    o.sizes = {12, 2, 2, 3, 2};
    o.batch = 4;
    o.learning_rate = 1e-2;
    o.validate_every = 0;
    o.checkpoint_minutes = 1e9;
    return o;
  };
  TrainOptions straight = options(testing::temp_dir("style-straight"));
  straight.steps = 6;
  train(straight, lines, {});
  TrainOptions first = options(testing::temp_dir("style-split"));
  first.steps = 3;
  train(first, lines, {});
  TrainOptions second = first;
  second.steps = 6;
  second.resume = true;
  train(second, lines, {});
  const ModelFile a = load_model_file(
      straight.checkpoint_path.empty() ? straight.model_path + ".ckpt" : straight.checkpoint_path);
  const ModelFile b = load_model_file(second.model_path + ".ckpt");
  ASSERT_TRUE(a.tensors.count("p/writer_styles"));
  ASSERT_TRUE(a.tensors.count("m/writer_styles"));
  for (const auto& [name, tensor] : a.tensors)
    EXPECT_EQ(tensor.data, b.tensors.at(name).data) << name;
}

// Resuming on a corpus that numbers its writers otherwise would read each writer's vector for
// another person: refused, naming the checkpoint; the same writers resume.
TEST(StyleVector, ResumeOnACorpusWithOtherWritersIsRefused) {
  std::vector<Line> lines = writer_lines(1, 0.3f, 1);
  for (const Line& l : writer_lines(2, -0.3f, 9)) lines.push_back(l);
  TrainOptions o;
  o.model_path = testing::temp_dir("style-renumbered") + "/model.psrnn";
  o.sizes = {12, 2, 2, 3, 2};
  o.batch = 4;
  o.steps = 2;
  o.validate_every = 0;
  o.corpus_record = {{"writer_names", {"site/ann", "site/bob"}}};
  train(o, lines, {});
  o.resume = true;
  o.steps = 3;
  o.corpus_record = {{"writer_names", {"site/ann", "site/amy", "site/bob"}}};
  try {
    train(o, lines, {});
    ADD_FAILURE() << "resumed on a corpus with other writers";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("model.psrnn.ckpt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("numbers its writers otherwise"), std::string::npos);
  }
  o.corpus_record = {{"writer_names", {"site/ann", "site/bob"}}};
  EXPECT_NO_THROW(train(o, lines, {}));
}

// Trains a tiny network with style vectors of 2 on two writers who lean opposite ways.
ModelFile two_writer_model(const std::string& dir, std::vector<Line>* left_lines = nullptr) {
  std::vector<Line> lines = writer_lines(10, 0.6f, 1);
  const std::vector<Line> left = writer_lines(20, -0.6f, 1);
  lines.insert(lines.end(), left.begin(), left.end());
  if (left_lines) *left_lines = writer_lines(20, -0.6f, 31);  // other lines of the same writer
  TrainOptions o;
  o.model_path = dir + "/two.psrnn";
  o.sizes = {12, 2, 2, 3, 2};
  o.batch = 4;
  o.steps = 150;
  o.learning_rate = 1e-2;
  o.style_l2 = 1e-3;
  o.validate_every = 0;
  o.checkpoint_minutes = 1e9;
  train(o, lines, {});
  return load_model_file(o.model_path);
}

std::vector<float> row(const ModelFile& model, int64_t r) {
  const Tensor& t = model.tensors.at("p/writer_styles");
  const int64_t s = t.shape.at(1);
  return {t.data.begin() + r * s, t.data.begin() + (r + 1) * s};
}

TEST(StyleVector, TrainingLearnsVectorsThatTellTwoWritersApart) {
  const ModelFile model = two_writer_model(testing::temp_dir("style-two"));
  const ModelInfo info = info_from_json(model.header, "");
  ASSERT_EQ(model.header.at("style_writers"), (std::vector<int>{10, 20}));
  std::vector<Example> right, left;
  for (const Line& l : writer_lines(10, 0.6f, 1)) right.push_back(encode(l, info));
  for (const Line& l : writer_lines(20, -0.6f, 1)) left.push_back(encode(l, info));
  const auto r = row(model, 0), l = row(model, 1);
  // Each writer's lines are likelier with their own vector than with the other's.
  const double right_own = torch_loss(model, right, r), right_other = torch_loss(model, right, l);
  const double left_own = torch_loss(model, left, l), left_other = torch_loss(model, left, r);
  EXPECT_LT(right_own, right_other - 0.2) << right_own << " vs " << right_other;
  EXPECT_LT(left_own, left_other - 0.2) << left_own << " vs " << left_other;
  // The sampler reads the vectors as libtorch does.
  const auto torch_out = torch_outputs(model, left.at(1), l);
  EXPECT_LT(worst_difference(torch_out, Sampler(model, "<two>").outputs(left.at(1), l)), 1e-4);
  EXPECT_GT(worst_difference(torch_out, torch_outputs(model, left.at(1), r)), 1e-2);
}

TEST(StyleVector, SamplerTakesAStyleOnlyFromANetworkWithStyleInputs) {
  const Sampler plain(strong_model(0), "<plain>");
  SampleOptions so;
  so.style = {0.5f, 0.5f};
  EXPECT_THROW(plain.sample({"ab"}, so), std::invalid_argument);
  EXPECT_THROW(random_writer(plain.info(), 1), std::invalid_argument);
  const Sampler styled(strong_model(2), "<styled>");
  so.style = {0.5f};
  EXPECT_THROW(styled.sample({"ab"}, so), std::invalid_argument);
  so.style = {0.5f, NAN};
  EXPECT_THROW(styled.sample({"ab"}, so), std::invalid_argument);
  // Its file has no distribution of writers: no random writer, with a clear message.
  EXPECT_THROW(random_writer(styled.info(), 1), std::invalid_argument);
  ModelInfo info = styled.info();
  info.style_mean = {1.0f, -1.0f};
  info.style_std = {0.0f, 0.5f};
  const auto a = random_writer(info, 1), b = random_writer(info, 2);
  EXPECT_EQ(a, random_writer(info, 1));
  EXPECT_NE(a, b);
  EXPECT_EQ(a[0], 1.0f);  // a dimension every writer shares is drawn as it is
}

std::vector<float> ink_coordinates(const ink::Ink& ink) {
  std::vector<float> out;
  for (const auto& stroke : ink.strokes)
    for (const auto& p : stroke) {
      out.push_back(float(p.x));
      out.push_back(float(p.y));
    }
  return out;
}

TEST(StyleVector, TheEngineWritesARandomWriterBySeed) {
  const std::string dir = testing::temp_dir("style-engine");
  ModelFile model = strong_model(2);
  ModelInfo info = tiny_info(2);
  info.style_mean = {0.0f, 0.0f};
  info.style_std = {2.0f, 2.0f};
  const nlohmann::json header = info_to_json(info);
  for (const auto& [key, value] : header.items()) model.header[key] = value;
  // A fast-moving attention, so the random network finishes its line.
  for (int j = 0; j < 2; ++j) model.tensors.at("p/win_b").data[size_t(4 + j)] = -1.0f;
  save_model_file(model, dir + "/styled.psrnn");
  auto engine = make_rnn_engine(dir + "/styled.psrnn", 1);
  Options o;
  o.style = "none";
  const auto average = ink_coordinates(engine->write_line("abc", o));
  o.writer = "random";
  const auto one = ink_coordinates(engine->write_line("abc", o));
  EXPECT_EQ(ink_coordinates(engine->write_line("abc", o)), one);  // the same seed, the same writer
  o.writer_seed = 2;
  const auto two = ink_coordinates(engine->write_line("abc", o));
  EXPECT_NE(one, average);
  EXPECT_NE(one, two);
  o.writer = "bob";
  EXPECT_THROW(engine->write_line("abc", o), std::invalid_argument);
  // A network without style inputs has no writers to draw.
  save_model_file(strong_model(0), dir + "/plain.psrnn");
  o.writer = "random";
  EXPECT_THROW(make_rnn_engine(dir + "/plain.psrnn", 1)->write_line("abc", o),
               std::invalid_argument);
}

TEST(StyleVector, TheEngineWritesATrainingWriterByNumber) {
  const std::string dir = testing::temp_dir("style-by-number");
  const ModelFile model = two_writer_model(dir);
  // Writer 20 is the table's second row.
  EXPECT_EQ(training_writer(model, 20), row(model, 1));
  EXPECT_EQ(training_writer(model, 10), row(model, 0));
  try {
    training_writer(model, 15);
    ADD_FAILURE() << "writer 15 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("numbered 10 to 20"), std::string::npos) << e.what();
  }
  EXPECT_THROW(training_writer(strong_model(0), 10), std::invalid_argument);

  auto engine = make_rnn_engine(dir + "/two.psrnn", 1);
  Options o;
  o.style = "none";
  o.writer = "20";
  const auto left = ink_coordinates(engine->write_line("abc", o));
  EXPECT_EQ(ink_coordinates(engine->write_line("abc", o)), left);
  o.writer = "10";
  EXPECT_NE(ink_coordinates(engine->write_line("abc", o)), left);
  o.writer = "15";
  EXPECT_THROW(engine->write_line("abc", o), std::invalid_argument);
  o.writer = "99999999999";  // not a number an int holds: an unknown writer, not a crash
  EXPECT_THROW(engine->write_line("abc", o), std::invalid_argument);
}

// The synthetic writer as samples for adapt (millimetres, x-height 2.5 mm as the corpus).
std::vector<StyleSample> samples_of(const std::vector<Line>& lines) {
  std::vector<StyleSample> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    corpus::Record r;
    r.text = lines[i].text;
    float x = 0, y = 0;
    for (const auto& o : lines[i].offsets) {
      x += o[0] * 2.5f;
      y += o[1] * 2.5f;
      r.points.push_back({x, y, o[2]});
    }
    StyleSample s;
    s.text = r.text;
    s.ink = corpus::ink_from_record(r);
    s.x_height = 2.5;
    s.label = "line " + std::to_string(i);
    out.push_back(s);
  }
  return out;
}

TEST(StyleVector, StyleFitMovesTheNetworkTowardsTheWriterAndCancelKeepsTheOldStyle) {
  const std::string dir = testing::temp_dir("style-fit");
  std::vector<Line> left;
  const ModelFile model = two_writer_model(dir, &left);
  const std::string base = dir + "/two.psrnn";
  AdaptOptions o;
  o.model_path = base;
  o.style = "leaning";
  o.output = dir + "/leaning.psstyle";
  o.trainable = Trainable::style;
  o.steps = 60;
  o.learning_rate = 0.05;
  o.heldout = 1;
  o.validate_every = 5;
  o.patience = 100;
  o.augment = false;
  o.threads = 1;
  const AdaptResult r = adapt_style(o, samples_of(left));
  ASSERT_TRUE(r.saved);
  EXPECT_LT(r.train_after, r.train_before - 0.1) << r.train_before << " -> " << r.train_after;
  EXPECT_LT(r.heldout_after, r.heldout_before) << r.heldout_before << " -> " << r.heldout_after;
  const ModelFile base_file = load_model_file(base);
  const StyleFile style = load_style_file(o.output, base_file);
  EXPECT_TRUE(style.parameters.empty());  // the network stays as it was
  ASSERT_EQ(style.style_vector.size(), 2u);
  EXPECT_EQ(style.record.at("trainable"), "style");

  // A cancelled fit leaves the style file as it was.
  std::ifstream in(o.output, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  std::atomic<bool> cancel{true};
  const AdaptResult cancelled = adapt_style(o, samples_of(left), {}, &cancel);
  EXPECT_TRUE(cancelled.cancelled);
  EXPECT_FALSE(cancelled.saved);
  std::ifstream again(o.output, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(again), {}), bytes);

  // A network without style inputs has no vector to fit: a clear error before any work.
  const std::string plain = dir + "/plain.psrnn";
  save_model_file(strong_model(0), plain);
  o.model_path = plain;
  EXPECT_THROW(adapt_style(o, samples_of(left)), std::invalid_argument);
}

}  // namespace
}  // namespace synth::rnn
