// From UNIPEN-format files to a trained network, end to end at toy size: the corpus writer's
// output is what the trainer reads, its rate reaches the model, and the model's ink is timed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "synth/corpus/unipen_corpus.h"
#include "synth/rnn/corpus_lines.h"
#include "synth/rnn/line_ink.h"
#include "synth/rnn/sampler.h"
#include "synth/rnn/tests/synthetic.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

namespace fs = std::filesystem;

// A writer's line as UNIPEN samples: the synthetic zig-zags of the text at 10 points per mm,
// y up as many sites record it, one .PEN_DOWN block per stroke.
std::string pen_data(const std::string& text, uint64_t seed) {
  std::ostringstream s;
  bool open = false;
  for (const auto& p : testing::synthetic_points(text, seed)) {
    if (!open) s << ".PEN_DOWN\n";
    open = true;
    // Denser samples than the synthetic points, so 100 Hz is a believable pen.
    s << std::lround(p[0] * 10) << " " << std::lround(-p[1] * 10) << "\n";
    if (p[2] > 0.5f) {
      s << ".PEN_UP\n";
      open = false;
    }
  }
  return s.str();
}

TEST(UnipenTraining, ATinyNetworkTrainsOnUnipenFormatLines) {
  const fs::path root = fs::path(testing::temp_dir("unipen-release"));
  fs::remove_all(root);
  fs::create_directories(root / "data/8/zz");
  fs::create_directories(root / "include/zz/data");
  std::ofstream(root / "include/zz/zz.doc")
      << ".VERSION 1.0\n.X_POINTS_PER_MM 10\n.Y_POINTS_PER_MM 10\n.POINTS_PER_SECOND 100\n"
         ".COORD X Y\n";
  const std::vector<std::string> texts = {"abc cab", "bca abc", "cab bca", "acb bac"};
  for (int w = 0; w < 8; ++w) {
    std::string pen = ".WRITER_ID writer" + std::to_string(w) + "\n";
    std::string dat = ".INCLUDE zz/zz.doc\n.INCLUDE zz/data/w" + std::to_string(w) + ".dat\n";
    size_t component = 0;
    for (size_t i = 0; i < texts.size(); ++i) {
      const std::string ink = pen_data(texts[i], uint64_t(w * 10 + i));
      size_t blocks = 0;
      for (size_t at = 0; (at = ink.find(".PEN_", at)) != std::string::npos; ++at) ++blocks;
      dat += ".SEGMENT TEXT " + std::to_string(component) + "-" +
             std::to_string(component + blocks - 1) + " OK \"" + texts[i] + "\"\n";
      component += blocks;
      pen += ink;
    }
    std::ofstream(root / ("include/zz/data/w" + std::to_string(w) + ".dat")) << pen;
    std::ofstream(root / ("data/8/zz/w" + std::to_string(w) + ".dat")) << dat;
  }
  corpus::unipen::CorpusOptions co;
  co.root = root.string();
  co.out_dir = (root / "corpus").string();
  co.line.min_chars = 4;
  co.line.min_width_per_char = 0.05;  // the zig-zags are not people's proportions
  co.line.max_width_per_char = 40;
  co.valid_fraction = 0.2;
  co.test_fraction = 0;
  const auto report = corpus::unipen::build_corpus(co);
  ASSERT_GE(report.meta.train_lines, 16u) << report.table();

  PrepareOptions prep;
  prep.spacing = 0;  // every point, as sampled in time
  const CorpusLines data = read_corpus_lines(co.out_dir, prep);
  EXPECT_EQ(data.record.value("rate_hz", 0.0), 40.0);
  TrainOptions o;
  o.model_path = (root / "model.psrnn").string();
  o.sizes = {12, 2, 2, 3};
  o.batch = 4;
  o.steps = 3;
  o.learning_rate = 1e-2;
  o.validate_every = 0;
  o.checkpoint_minutes = 1e9;
  o.points_per_second = data.record["rate_hz"].get<double>();
  train(o, data.train, data.valid);

  const ModelFile model = load_model_file(o.model_path);
  EXPECT_EQ(model.header["points_per_second"], 40.0);
  Sampler sampler(model, o.model_path);
  SampleOptions so;
  so.seed = 3;
  so.max_points_per_char = 8;
  const auto lines = sampler.sample({"abc"}, so, nullptr, {0});
  ASSERT_EQ(lines.size(), 1u);
  const ink::Ink ink = offsets_to_ink(lines[0].offsets, 2.5, "abc", 40);
  double last = -1;
  size_t points = 0;
  for (const auto& s : ink.strokes)
    for (const auto& p : s) {
      EXPECT_GT(p.t, last);
      last = p.t;
      ++points;
    }
  EXPECT_GT(points, 1u);
  fs::remove_all(root);
}

}  // namespace
}  // namespace synth::rnn
