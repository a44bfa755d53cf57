// Lines read by a network (priming, post-training samples) get the point density of its training
// lines: resampled in time for a network trained in time, in space otherwise.
#include "synth/rnn/resampling.h"

#include <gtest/gtest.h>

#include "synth/rnn/style.h"

namespace synth::rnn {
namespace {

// A 2 s stroke along x of 4 x-heights, and a dot, at 100 points per second.
ink::Ink timed_line() {
  ink::Ink ink;
  ink.text = "ab";
  ink::Stroke s;
  for (int i = 0; i <= 200; ++i) s.push_back({0.02 * i, -0.5, 0.01 * i});
  ink.strokes = {s, {{5, -1, 2.2}, {5.01, -1, 2.21}}};
  return ink;
}

TEST(Resampling, FromTheModelHeader) {
  ModelFile timed;
  timed.header = {{"points_per_second", 40.0}};
  EXPECT_EQ(model_resampling(timed).points_per_second, 40.0);
  ModelFile spaced;
  spaced.header = {{"training", {{"corpus", {{"spacing_x_heights", 0.22}}}}}};
  EXPECT_EQ(model_resampling(spaced).points_per_second, 0.0);
  EXPECT_EQ(model_resampling(spaced).spacing, 0.22);
  EXPECT_EQ(model_resampling(ModelFile{}).spacing, 0.12);
}

TEST(Resampling, TimedInkIsResampledInTimeForANetworkTrainedInTime) {
  Resampling r;
  r.points_per_second = 40;
  const NetworkPoints np = network_points(timed_line(), r);
  EXPECT_EQ(np.spacing, 0.0);
  // 2 s at 40 Hz: 81 points, then the dot's 2.
  EXPECT_EQ(np.points.size(), 83u);
  EXPECT_EQ(np.points[80][2], 1.0f);
}

TEST(Resampling, UntimedInkIsSpacedAsTheTrainingPointsWere) {
  Resampling r;
  r.points_per_second = 40;
  ink::Ink ink = timed_line();
  for (auto& s : ink.strokes)
    for (auto& p : s) p.t = 0;
  const NetworkPoints np = network_points(ink, r);
  EXPECT_GT(np.spacing, 0.1);
  EXPECT_EQ(np.points.size(), 203u);  // all of them; prepare_line thins them at np.spacing
  Resampling spaced;
  spaced.spacing = 0.3;
  EXPECT_EQ(network_points(timed_line(), spaced).spacing, 0.3);
}

TEST(Resampling, APrimingLineHasTheNetworksDensity) {
  ModelInfo info;
  info.alphabet = "ab";
  Resampling timed;
  timed.points_per_second = 40;
  Resampling spaced;
  spaced.spacing = 0.5;
  const size_t in_time = priming_from_ink(timed_line(), info, timed).line.offsets.size();
  const size_t in_space = priming_from_ink(timed_line(), info, spaced).line.offsets.size();
  EXPECT_NE(in_time, in_space);
  EXPECT_GT(in_time, 60u);
}

}  // namespace
}  // namespace synth::rnn
