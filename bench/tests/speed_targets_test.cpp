// The headline targets of `penscript bench speed --shaping all` (docs/benchmarks.md), held: the A5
// page as `penscript write` sends it (simplified, ordered, ramped travel, look-ahead) is at least
// 2x faster than the paper's stop-and-go machine on the same text, and within 1.5x of the physical
// lower bound. These are machine times of the virtual machine, simulated step by step and so
// exactly the same on every run and every computer: a change that loses the targets fails here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bench/shaping.h"
#include "bench/speed.h"
#include "machine/profile.h"

namespace {

TEST(SpeedTargets, TheA5PageIsTwiceThePapersSpeedAndWithinOneAndAHalfOfTheBound) {
  const machine::Profile profile = machine::default_profile();
  bench::SpeedOptions o;  // the command's defaults: the font engine, seed 1, x-height 2.5 mm
  o.synth.seed = 1;
  o.synth.x_height_mm = 2.5;
  o.shaping = bench::shaping_from_name("all", profile);
  const nlohmann::json j = bench::run_speed(profile, o);
  const double look = j["page_time_s"], paper = j["paper_page_time_s"], bound = j["lower_bound_s"];
  const std::string times = "look-ahead " + std::to_string(look) + " s, the paper's " +
                            std::to_string(paper) + " s, lower bound " + std::to_string(bound) +
                            " s";
  EXPECT_GE(paper, 2 * look) << times;
  EXPECT_LE(look, 1.5 * bound) << times;
  EXPECT_GE(look, bound) << "faster than physically possible: " << times;
  EXPECT_EQ(j["underruns"].get<int>(), 0);
  EXPECT_TRUE(j["targets"]["rate_jumps_within_jerk"].get<bool>())
      << "an axis's rate jumped by " << j["max_rate_jump_steps_s"] << " steps/s at a junction";
  // The page is the benchmark's: the whole A5 text, every stroke drawn.
  EXPECT_GT(j["page"]["text_chars"].get<int>(), 600);
  EXPECT_EQ(j["drawn_strokes"], j["page"]["strokes"]);
  // The flags the command reports say the same.
  for (const char* target : {"speedup_ge_2", "within_1.5_of_lower_bound", "underruns_zero"})
    EXPECT_TRUE(j["targets"][target].get<bool>()) << target;
}

}  // namespace
