#include "synth/rnn/trainer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "synth/rnn/tests/synthetic.h"

namespace synth::rnn {
namespace {

const std::vector<std::string> kTexts = {"abc", "cab a", "bca", "ab ba"};

TrainOptions tiny_options(const std::string& dir) {
  TrainOptions o;
  o.model_path = dir + "/model.psrnn";
  o.sizes = {12, 2, 2, 3};
  o.batch = 4;
  o.learning_rate = 1e-2;
  o.validate_every = 0;
  o.checkpoint_minutes = 1e9;  // checkpoints only where the test asks (and at the end)
  return o;
}

// The training log's lines: its header, then a row a step.
std::vector<std::string> log_lines(const TrainOptions& o) {
  std::ifstream in(o.model_path + ".log.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

bool is_log_header(const std::string& line) {
  return line.rfind("step,epoch,", 0) == 0;
}

TEST(Trainer, TinyModelOverfitsOneBatch) {
  const std::string dir = testing::temp_dir("overfit");
  const auto lines = testing::synthetic_lines(kTexts, 3);
  TrainOptions o = tiny_options(dir);
  o.steps = 120;
  train(o, lines, {});
  const ModelFile trained = load_model_file(o.model_path);
  const ModelInfo info = info_from_json(trained.header, o.model_path);
  std::vector<Example> examples;
  for (const Line& l : lines) examples.push_back(encode(l, info));
  const double before = torch_loss(initial_model(info, o.seed), examples);
  const double after = torch_loss(trained, examples);
  // Gradients reach every layer: the loss falls well below the untrained network's.
  EXPECT_LT(after, before - 1.5) << "before " << before << " after " << after;
}

TEST(Trainer, MakesTheFoldersOfWhatItWrites) {
  const std::string dir = testing::temp_dir("folders");
  TrainOptions o = tiny_options(dir);
  o.model_path = dir + "/runs/anna/model.psrnn";
  o.checkpoint_path = dir + "/checkpoints/model.ckpt";
  o.steps = 1;
  train(o, testing::synthetic_lines(kTexts, 1), {});
  EXPECT_TRUE(std::ifstream(o.model_path).good());
  EXPECT_TRUE(std::ifstream(o.checkpoint_path).good());
  EXPECT_TRUE(std::ifstream(o.model_path + ".log.csv").good());
}

TEST(Trainer, ResumeAfterStopMatchesUninterruptedRun) {
  const auto lines = testing::synthetic_lines(kTexts, 5);
  const std::string straight_dir = testing::temp_dir("straight");
  TrainOptions straight = tiny_options(straight_dir);
  straight.steps = 6;
  train(straight, lines, {});

  // The same run, stopped after the checkpoint at step 3 (as if killed), then resumed.
  const std::string split_dir = testing::temp_dir("split");
  TrainOptions first = tiny_options(split_dir);
  first.steps = 3;
  train(first, lines, {});
  TrainOptions second = first;
  second.steps = 6;
  second.resume = true;
  const TrainResult r = train(second, lines, {});
  EXPECT_EQ(r.steps, 6);
  // The resumed run's log goes on from the checkpoint: one header, a row for each of the 6 steps.
  const std::vector<std::string> log = log_lines(second);
  ASSERT_EQ(log.size(), 7u);
  EXPECT_TRUE(is_log_header(log[0])) << log[0];
  for (size_t i = 1; i < log.size(); ++i) EXPECT_FALSE(is_log_header(log[i])) << log[i];

  const ModelFile a = load_model_file(straight.model_path);
  const ModelFile b = load_model_file(second.model_path);
  ASSERT_EQ(a.tensors.size(), b.tensors.size());
  for (const auto& [name, tensor] : a.tensors) {
    ASSERT_TRUE(b.tensors.count(name)) << name;
    EXPECT_EQ(tensor.data, b.tensors.at(name).data) << name;
  }
  // And the weights did move: the test would not notice a trainer that does nothing otherwise.
  const ModelFile start = initial_model(info_from_json(a.header, ""), straight.seed);
  EXPECT_NE(start.tensors.at("p/out_w").data, a.tensors.at("p/out_w").data);
}

TEST(Trainer, WarmStartBeginsFromTheGivenNetwork) {
  const auto lines = testing::synthetic_lines(kTexts, 3);
  TrainOptions first = tiny_options(testing::temp_dir("warm-from"));
  first.steps = 4;
  train(first, lines, {});
  const ModelFile from = load_model_file(first.model_path);

  // One step at learning rate 0 from it: the same weights, a fresh run that says where it started.
  TrainOptions warm = tiny_options(testing::temp_dir("warm-to"));
  warm.init_model_path = first.model_path;
  warm.sizes = {20, 1, 3, 4};  // ignored: the sizes come from the network started from
  warm.steps = 1;
  warm.learning_rate = 0;
  warm.points_per_second = 40;
  const TrainResult r = train(warm, lines, {});
  EXPECT_EQ(r.steps, 1);
  const std::vector<std::string> log = log_lines(warm);  // a new log: its header and one step
  ASSERT_EQ(log.size(), 2u);
  EXPECT_TRUE(is_log_header(log[0])) << log[0];
  EXPECT_EQ(log[1].rfind("1,", 0), 0u) << log[1];
  const ModelFile same = load_model_file(warm.model_path);
  for (const auto& [name, tensor] : from.tensors)
    EXPECT_EQ(tensor.data, same.tensors.at(name).data) << name;
  EXPECT_EQ(same.header["training"]["warm_start"]["from"], first.model_path);
  EXPECT_EQ(same.header["points_per_second"], 40.0);

  // And training from there moves the weights.
  warm.steps = 3;
  warm.learning_rate = 1e-2;
  train(warm, lines, {});
  EXPECT_NE(load_model_file(warm.model_path).tensors.at("p/out_w").data,
            from.tensors.at("p/out_w").data);
}

TEST(Trainer, LearningRateFollowsItsScheduleAcrossAResume) {
  const auto lines = testing::synthetic_lines(kTexts, 3);
  // Rate 0 from step 3 on: steps 3 and 4 leave the weights of step 2, also when the run is
  // stopped after step 2 and resumed (the schedule is in the options, not the checkpoint).
  TrainOptions o = tiny_options(testing::temp_dir("lr-from"));
  o.learning_rate_from = parse_learning_rate_from({"3:0"});
  o.steps = 2;
  train(o, lines, {});
  const ModelFile at2 = load_model_file(o.model_path);
  o.steps = 4;
  o.resume = true;
  train(o, lines, {});
  const ModelFile at4 = load_model_file(o.model_path);
  for (const auto& [name, tensor] : at2.tensors)
    EXPECT_EQ(tensor.data, at4.tensors.at(name).data) << name;
  EXPECT_EQ(at4.header["training"]["learning_rate_from"], nlohmann::json::parse("[[3, 0.0]]"));

  // Without the schedule the same two steps move them.
  TrainOptions plain = tiny_options(testing::temp_dir("lr-plain"));
  plain.steps = 4;
  train(plain, lines, {});
  EXPECT_NE(load_model_file(plain.model_path).tensors.at("p/out_w").data,
            at2.tensors.at("p/out_w").data);
}

TEST(Trainer, LearningRateScheduleIsReadAndCheckedByItem) {
  TrainOptions o;
  o.learning_rate = 3e-4;
  o.learning_rate_from = parse_learning_rate_from({"9000:1e-5", "8000:1e-4"});
  EXPECT_DOUBLE_EQ(learning_rate_at(o, 1), 3e-4);
  EXPECT_DOUBLE_EQ(learning_rate_at(o, 7999), 3e-4);
  EXPECT_DOUBLE_EQ(learning_rate_at(o, 8000), 1e-4);
  EXPECT_DOUBLE_EQ(learning_rate_at(o, 9000), 1e-5);
  for (const std::string bad : {"8000", "x:1e-4", "8000:", "8000:fast", "0:1e-4", "-5:1e-4",
                                "8000:-1", "8000:nan", "12.5:1e-4"}) {
    try {
      parse_learning_rate_from({bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_learning_rate_from({"8000:1e-4", "8000:1e-5"}), std::invalid_argument);
}

TEST(Trainer, ResumeWithoutCheckpointIsAClearError) {
  const std::string dir = testing::temp_dir("nockpt");
  TrainOptions o = tiny_options(dir);
  o.resume = true;
  EXPECT_THROW(train(o, testing::synthetic_lines(kTexts, 1), {}), ModelError);
}

}  // namespace
}  // namespace synth::rnn
