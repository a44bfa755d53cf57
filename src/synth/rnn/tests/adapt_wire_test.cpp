// Post-training across the process boundary (adapt_wire.h, adapt_process.h): every field travels,
// ink at full precision, errors keep their type, and a helper that dies is an error that says so.
#include "synth/rnn/adapt_wire.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "synth/rnn/adapt_process.h"
#include "synth/rnn/model_file.h"

namespace synth::rnn {
namespace {

using nlohmann::json;

TEST(AdaptWire, TheRequestTravelsWhole) {
  AdaptRequest in;
  AdaptOptions& o = in.options;
  o.model_path = "m.psrnn";
  o.style = "ada";
  o.output = "out.psstyle";
  o.steps = 7;
  o.learning_rate = 3.25e-4;
  o.clip_norm = 2.5;
  o.trainable = Trainable::all;
  o.heldout = 2;
  o.validate_every = 3;
  o.patience = 4;
  o.augment = false;
  o.max_seconds = 12.5;
  o.seed = 123456789012345ull;
  o.threads = 3;
  o.l2_sp = 0.1;
  o.rehearsal = 5;
  StyleSample s;
  s.text = "ab";
  s.label = "line 1";
  s.x_height = 2.5;
  s.ink.text = "ab";
  s.ink.strokes = {{{0.1234567, -1.0000001, 0.0001}, {1.5, 2.25, 0.02}}, {{3, 4, 5}}};
  in.samples = {s, s};
  const AdaptRequest out = request_from_json(json::parse(request_to_json(in).dump()));
  EXPECT_EQ(out.options.model_path, "m.psrnn");
  EXPECT_EQ(out.options.style, "ada");
  EXPECT_EQ(out.options.output, "out.psstyle");
  EXPECT_EQ(out.options.steps, 7);
  EXPECT_EQ(out.options.learning_rate, 3.25e-4);
  EXPECT_EQ(out.options.clip_norm, 2.5);
  EXPECT_EQ(out.options.trainable, Trainable::all);
  EXPECT_EQ(out.options.heldout, 2u);
  EXPECT_EQ(out.options.validate_every, 3);
  EXPECT_EQ(out.options.patience, 4);
  EXPECT_FALSE(out.options.augment);
  EXPECT_EQ(out.options.max_seconds, 12.5);
  EXPECT_EQ(out.options.seed, 123456789012345ull);
  EXPECT_EQ(out.options.threads, 3);
  EXPECT_EQ(out.options.l2_sp, 0.1);
  EXPECT_EQ(out.options.rehearsal, 5u);
  ASSERT_EQ(out.samples.size(), 2u);
  EXPECT_EQ(out.samples[1].text, "ab");
  EXPECT_EQ(out.samples[1].label, "line 1");
  EXPECT_EQ(out.samples[1].x_height, 2.5);
  EXPECT_EQ(out.samples[1].ink.text, "ab");
  ASSERT_EQ(out.samples[1].ink.strokes.size(), 2u);
  // To the last bit, not rounded as ink JSON files are.
  EXPECT_EQ(out.samples[1].ink.strokes[0][0].x, 0.1234567);
  EXPECT_EQ(out.samples[1].ink.strokes[0][0].y, -1.0000001);
  EXPECT_EQ(out.samples[1].ink.strokes[0][0].t, 0.0001);
  EXPECT_EQ(out.samples[1].ink.strokes[1][0].y, 4.0);
}

TEST(AdaptWire, ProgressAndResultTravelAndADivergedLossIsNaN) {
  AdaptProgress p;
  p.step = 3;
  p.total = 9;
  p.train_loss = -1.25;
  p.batch_lines = 11;
  p.heldout_loss = std::nan("");
  p.evaluated = true;
  p.best_heldout = -0.5;
  p.rehearsal_loss = 0.75;
  p.best_step = 2;
  p.seconds = 1.5;
  const AdaptProgress q = progress_from_json(json::parse(progress_to_json(p).dump()));
  EXPECT_EQ(q.step, 3);
  EXPECT_EQ(q.total, 9);
  EXPECT_EQ(q.train_loss, -1.25);
  EXPECT_EQ(q.batch_lines, 11u);
  EXPECT_TRUE(std::isnan(q.heldout_loss));
  EXPECT_TRUE(q.evaluated);
  EXPECT_EQ(q.best_heldout, -0.5);
  EXPECT_EQ(q.rehearsal_loss, 0.75);
  EXPECT_EQ(q.best_step, 2);
  EXPECT_EQ(q.seconds, 1.5);

  AdaptResult r;
  r.path = "s.psstyle";
  r.saved = true;
  r.cancelled = true;
  r.stopped_early = true;
  r.steps = 5;
  r.best_step = 4;
  r.train_before = 1;
  r.train_after = 0.5;
  r.heldout_before = 2;
  r.heldout_after = 1.5;
  r.rehearsal_before = 3;
  r.rehearsal_after = 3.5;
  r.train_lines = 6;
  r.heldout_lines = 1;
  r.heldout_samples = {4};
  r.priming_text = "abc";
  r.seconds = 9.5;
  const AdaptResult b = result_from_json(json::parse(result_to_json(r).dump()));
  EXPECT_EQ(b.path, "s.psstyle");
  EXPECT_TRUE(b.saved && b.cancelled && b.stopped_early);
  EXPECT_EQ(b.steps, 5);
  EXPECT_EQ(b.best_step, 4);
  EXPECT_EQ(b.train_before, 1);
  EXPECT_EQ(b.train_after, 0.5);
  EXPECT_EQ(b.heldout_before, 2);
  EXPECT_EQ(b.heldout_after, 1.5);
  EXPECT_EQ(b.rehearsal_before, 3);
  EXPECT_EQ(b.rehearsal_after, 3.5);
  EXPECT_EQ(b.train_lines, 6u);
  EXPECT_EQ(b.heldout_lines, 1u);
  EXPECT_EQ(b.heldout_samples, std::vector<size_t>{4});
  EXPECT_EQ(b.priming_text, "abc");
  EXPECT_EQ(b.seconds, 9.5);
}

TEST(AdaptWire, ErrorsKeepTheirType) {
  auto back = [](const std::exception& e) { return json::parse(error_to_json(e).dump()); };
  EXPECT_THROW(throw_error_from_json(back(SampleError("s: no text"))), SampleError);
  EXPECT_THROW(throw_error_from_json(back(ModelError("m: missing"))), ModelError);
  EXPECT_THROW(throw_error_from_json(back(std::invalid_argument("bad"))), std::invalid_argument);
  try {
    throw_error_from_json(back(std::logic_error("odd")));
    FAIL();
  } catch (const std::invalid_argument&) {
    FAIL() << "a logic_error is not an invalid_argument";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "odd");
  }
}

// A stand-in for penscript-torch: a shell script in a folder of its own.
class FakeHelper : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("penscript-fake-helper-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    unsetenv("PENSCRIPT_TORCH_HELPER");
    std::filesystem::remove_all(dir_);
  }
  void helper(const std::string& script) {
    const std::string path = (dir_ / "penscript-torch").string();
    std::ofstream(path) << "#!/bin/sh\n" << script;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
    setenv("PENSCRIPT_TORCH_HELPER", path.c_str(), 1);
  }
  std::filesystem::path dir_;
};

TEST_F(FakeHelper, AHelperThatDiesIsAnErrorThatSaysHow) {
  AdaptProgress p;
  p.step = 1;
  helper("cat > /dev/null\necho '" + json{{"progress", progress_to_json(p)}}.dump() +
         "'\nkill -9 $$\n");
  int steps = 0;
  try {
    adapt_in_helper({}, {}, [&](const AdaptProgress& q) { steps = q.step; });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("killed by signal 9"), std::string::npos) << e.what();
  }
  EXPECT_EQ(steps, 1) << "the progress before the end was reported";
}

TEST_F(FakeHelper, TheHelpersErrorAndResultComeBack) {
  helper("cat > /dev/null\necho '" +
         json{{"error", error_to_json(SampleError("line 2: no text"))}}.dump() + "'\nexit 1\n");
  EXPECT_THROW(adapt_in_helper({}, {}), SampleError);
  AdaptResult r;
  r.path = "x.psstyle";
  r.saved = true;
  // The request arrives on standard input: the script answers only if it has the style's name.
  helper("grep -q '\"style\":\"ada\"' && echo '" + json{{"result", result_to_json(r)}}.dump() +
         "'\n");
  AdaptOptions o;
  o.style = "ada";
  const AdaptResult back = adapt_in_helper(o, {});
  EXPECT_EQ(back.path, "x.psstyle");
  EXPECT_TRUE(back.saved);
}

}  // namespace
}  // namespace synth::rnn
