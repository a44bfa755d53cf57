#include "synth/rnn/dataset.h"

#include <gtest/gtest.h>

#include <set>

#include "synth/rnn/line_ink.h"
#include "synth/rnn/tests/synthetic.h"

namespace synth::rnn {
namespace {

TEST(Dataset, ResamplingKeepsStrokeEndsAndTotalDisplacement) {
  // Two strokes of dense points; 10 mm x-height.
  std::vector<std::array<float, 3>> points;
  for (int i = 0; i <= 100; ++i) points.push_back({float(i) * 0.1f, 0, i == 100 ? 1.0f : 0.0f});
  for (int i = 0; i <= 50; ++i) points.push_back({12, -float(i) * 0.1f, i == 50 ? 1.0f : 0.0f});
  PrepareOptions o;
  o.x_height_mm = 10;
  o.spacing = 0.2;  // 2 mm
  const Line line = prepare_line("ab", points, o);
  int ends = 0;
  double x = 0, y = 0;
  for (const auto& p : line.offsets) {
    ends += p[2] > 0.5f;
    x += p[0];
    y += p[1];
  }
  EXPECT_EQ(ends, 2);
  EXPECT_NEAR(x, 1.2, 1e-5);  // x-heights
  EXPECT_NEAR(y, -0.5, 1e-5);
  EXPECT_LT(line.offsets.size(), 12u);
  EXPECT_GT(line.offsets.size(), 6u);
}

TEST(Dataset, AlphabetAndNormalisation) {
  const auto lines = testing::synthetic_lines({"cab", "a b"}, 1);
  EXPECT_EQ(collect_alphabet(lines), " abc");
  const Normalisation n = offset_statistics(lines);
  EXPECT_GT(n.std[0], 0);
  EXPECT_GT(n.std[1], 0);
  ModelInfo info;
  info.alphabet = " abc";
  info.norm = n;
  const Example ex = encode(lines[0], info);
  EXPECT_EQ(ex.chars, (std::vector<int>{3, 1, 2}));
  Line bad = lines[0];
  bad.text = "cad";
  EXPECT_THROW(encode(bad, info), std::invalid_argument);
}

TEST(Dataset, BatchOrderIsAPermutationFixedBySeedAndEpoch) {
  std::vector<size_t> lengths;
  for (size_t i = 0; i < 100; ++i) lengths.push_back((i * 37) % 50);
  const BatchOrder order(lengths, 8, 5);
  ASSERT_EQ(order.batches_per_epoch(), 12u);
  std::set<size_t> seen;
  for (size_t b = 0; b < 12; ++b)
    for (size_t i : order.batch(0, b)) EXPECT_TRUE(seen.insert(i).second);
  EXPECT_EQ(seen.size(), 96u);
  const BatchOrder same(lengths, 8, 5), other(lengths, 8, 6);
  EXPECT_EQ(order.batch(3, 4), same.batch(3, 4));
  EXPECT_NE(order.batch(0, 0), other.batch(0, 0));
  EXPECT_NE(order.batch(0, 0), order.batch(1, 0));
  EXPECT_THROW(BatchOrder(lengths, 200, 1), std::invalid_argument);
}

TEST(LineInk, BaselineIsFoundAndMovedToZero) {
  // Letters as arcs whose bottoms sit on y = 3 mm, plus one descender reaching y = 6 mm.
  ink::Ink ink;
  for (int k = 0; k < 6; ++k) {
    ink::Stroke s;
    for (int i = 0; i <= 10; ++i) {
      const double a = 3.14159 * i / 10;
      s.push_back({5.0 + k * 3 + std::cos(a), 3 - 2.5 * std::sin(a), 0});
    }
    ink.strokes.push_back(s);
  }
  ink.strokes.push_back({{25, 3, 0}, {25, 6, 0}, {26, 5, 0}});
  const Baseline b = estimate_baseline(ink, 2.5);
  EXPECT_NEAR(b.offset, 3.0, 0.05);
  EXPECT_NEAR(b.slope, 0.0, 0.01);
  place_on_baseline(ink, 2.5);
  EXPECT_NEAR(ink::bounds(ink).min_x, 0.0, 1e-9);
  EXPECT_NEAR(estimate_baseline(ink, 2.5).offset, 0.0, 0.05);
}

TEST(LineInk, OffsetsBecomeStrokesInMillimetres) {
  const ink::Ink ink = offsets_to_ink({{1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, -1, 1}}, 2.0, "ab");
  ASSERT_EQ(ink.strokes.size(), 2u);
  EXPECT_EQ(ink.text, "ab");
  EXPECT_DOUBLE_EQ(ink.strokes[0][1].x, 4.0);
  EXPECT_DOUBLE_EQ(ink.strokes[1][0].y, 2.0);
  EXPECT_EQ(ink.strokes[1][1].t, 0.0);  // a network not trained in time gives no time stamps
}

TEST(LineInk, ANetworkSampledInTimeGivesTimeStamps) {
  // At 40 points per second each step on the paper is 25 ms; the lift between strokes takes the
  // estimated time in the air for its jump (here 1 x-height).
  const ink::Ink ink = offsets_to_ink({{1, 0, 0}, {1, 0, 1}, {1, 0, 0}, {0, -1, 1}}, 2.0, "ab", 40);
  ASSERT_EQ(ink.strokes.size(), 2u);
  EXPECT_DOUBLE_EQ(ink.strokes[0][0].t, 0.0);
  EXPECT_DOUBLE_EQ(ink.strokes[0][1].t, 0.025);
  EXPECT_DOUBLE_EQ(ink.strokes[1][0].t, 0.025 + pen_up_seconds(1.0));
  EXPECT_DOUBLE_EQ(ink.strokes[1][1].t, 0.05 + pen_up_seconds(1.0));
  EXPECT_GT(pen_up_seconds(10), pen_up_seconds(1));
}

}  // namespace
}  // namespace synth::rnn
