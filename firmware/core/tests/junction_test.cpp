// The look-ahead planner's junction rules, read straight off the blocks it queues: the jerk rule
// (no axis's rate jumps by more than its jerk), junction deviation, stop-and-go, and where a pure
// Z move meets X/Y motion.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/core/planner.h"

namespace {

using fw::kX;
using fw::kY;
using fw::kZ;

fw::Config jerk_config(fw::JunctionRule rule = fw::JunctionRule::kJerk) {
  fw::Config c = fw::default_config();
  c.junction = rule;
  for (auto& a : c.axis) a.jerk = 300;
  return c;
}

// Queues moves from (1000, 1000, 1000) through `targets` and keeps the blocks.
class Queued {
 public:
  explicit Queued(const fw::Config& c) : config_(c), planner_(config_, queue_) {
    const int32_t start[3] = {1000, 1000, 1000};
    const int8_t dir[3] = {1, 1, 1};
    planner_.reset(start, dir);
  }
  void move(int32_t x, int32_t y, int32_t z) {
    const int32_t t[3] = {x, y, z};
    planner_.add_move(++id_, t, 0);
  }
  const fw::Block& block(uint32_t i) { return queue_.at(i); }
  // The path speed (steps/s) at which block i may be entered, and each axis's rate jump there.
  double entry(uint32_t i) { return std::sqrt(block(i).max_entry_v2); }
  double jump(uint32_t i, int axis) {
    return entry(i) * std::fabs(block(i).unit[axis] - block(i - 1).unit[axis]);
  }

 private:
  fw::Config config_;
  fw::BlockQueue queue_;
  fw::Planner planner_;
  uint32_t id_ = 0;
};

TEST(Junction, AnAxisThatReversesIsLimitedToItsJerk) {
  Queued q(jerk_config());
  q.move(1200, 1200, 1000);  // 45 degrees up and right
  q.move(1000, 1400, 1000);  // X reverses, Y goes on: a 90 degree corner
  // X's rate goes from +v/sqrt2 to -v/sqrt2: a jump of v*sqrt2, exactly the jerk.
  EXPECT_NEAR(q.jump(1, kX), 300.0, 1.0);
  EXPECT_NEAR(q.jump(1, kY), 0.0, 1e-3);
  EXPECT_NEAR(q.entry(1), 300.0 / std::sqrt(2.0), 1.0);
}

TEST(Junction, AFullReversalMeetsAtHalfTheJerk) {
  Queued q(jerk_config());
  q.move(1500, 1000, 1000);
  q.move(1100, 1000, 1000);
  EXPECT_NEAR(q.entry(1), 150.0, 1.0);
  EXPECT_NEAR(q.jump(1, kX), 300.0, 1.0);
}

TEST(Junction, AStraightContinuationIsNotSlowed) {
  for (fw::JunctionRule rule : {fw::JunctionRule::kJerk, fw::JunctionRule::kBoth}) {
    Queued q(jerk_config(rule));
    q.move(1300, 1100, 1000);
    q.move(1600, 1200, 1000);  // the same direction
    const fw::Block& b = q.block(1);
    EXPECT_FLOAT_EQ(b.max_entry_v2, b.nominal_path_v2) << "rule " << static_cast<int>(rule);
  }
}

TEST(Junction, BothIsTheLowerOfJerkAndDeviation) {
  Queued jerk(jerk_config(fw::JunctionRule::kJerk));
  Queued dev(jerk_config(fw::JunctionRule::kDeviation));
  Queued both(jerk_config(fw::JunctionRule::kBoth));
  for (Queued* q : {&jerk, &dev, &both}) {
    q->move(1300, 1000, 1000);
    q->move(1300, 1300, 1000);  // 90 degrees: deviation (0.01 mm) allows 167 steps/s, jerk 300
  }
  EXPECT_LT(dev.entry(1), jerk.entry(1));
  EXPECT_FLOAT_EQ(both.block(1).max_entry_v2, dev.block(1).max_entry_v2);
}

TEST(Junction, StopAndGoStopsAtEveryJunction) {
  fw::Config c = jerk_config();
  c.planner = fw::PlannerMode::kStopAndGo;
  Queued q(c);
  q.move(1300, 1100, 1000);
  q.move(1600, 1200, 1000);
  q.move(1600, 1200, 900);
  q.move(1800, 1200, 900);
  for (uint32_t i = 0; i < 4; ++i) EXPECT_EQ(q.block(i).max_entry_v2, 0.0f) << i;
}

// A stroke's end, its lift, the travel, the drop and the next stroke's start.
void queue_pen_cycle(Queued& q) {
  q.move(1300, 1000, 1000);  // 0: writing
  q.move(1300, 1000, 700);   // 1: lift (Z toward its switch is up)
  q.move(1600, 1400, 700);   // 2: travel
  q.move(1600, 1400, 1000);  // 3: drop
  q.move(1900, 1400, 1000);  // 4: writing
}

TEST(Junction, WithRestAtPaperThePenTouchesAndLeavesThePaperAtRestButMeetsTravelAtSpeed) {
  fw::Config c = jerk_config();
  c.rest_at_paper = true;
  Queued q(c);
  queue_pen_cycle(q);
  EXPECT_EQ(q.block(1).max_entry_v2, 0.0f) << "the writing ends at rest before the lift";
  EXPECT_NEAR(q.entry(2), 300.0, 1.0) << "Z stops and X/Y start: each rate jumps by v";
  EXPECT_NEAR(q.entry(3), 300.0, 1.0) << "X/Y stop and Z starts down";
  EXPECT_EQ(q.block(4).max_entry_v2, 0.0f) << "the pen touches the paper at rest";
}

// The default: the writing runs into the lift, and the drop into the writing, at the jerk. X
// stops from +v and Z starts at v: each rate jumps by v, so v is the jerk.
TEST(Junction, ByDefaultThePenTouchesAndLeavesThePaperAtTheJerk) {
  Queued q(jerk_config());
  queue_pen_cycle(q);
  EXPECT_NEAR(q.entry(1), 300.0, 1.0) << "X stops and Z starts up";
  EXPECT_NEAR(q.jump(1, kX), 300.0, 1.0);
  EXPECT_NEAR(q.jump(1, kZ), 300.0, 1.0);
  EXPECT_NEAR(q.entry(4), 300.0, 1.0) << "Z stops on the paper and X starts";
}

TEST(Junction, UnderDeviationAllPenMovesMeetAtRest) {
  Queued q(jerk_config(fw::JunctionRule::kDeviation));
  queue_pen_cycle(q);
  for (uint32_t i = 1; i < 5; ++i) EXPECT_EQ(q.block(i).max_entry_v2, 0.0f) << i;
}

TEST(Junction, ABacklashTakeUpStartsFromRestUnderEveryRule) {
  for (fw::JunctionRule rule :
       {fw::JunctionRule::kJerk, fw::JunctionRule::kDeviation, fw::JunctionRule::kBoth}) {
    fw::Config c = jerk_config(rule);
    c.axis[kX].backlash = 40;
    Queued q(c);
    q.move(1300, 1100, 1000);
    q.move(1290, 1400, 1000);  // X reverses: its play is taken up from rest
    EXPECT_NE(q.block(1).takeup_mask, 0);
    EXPECT_EQ(q.block(1).max_entry_v2, 0.0f);
  }
}

}  // namespace
