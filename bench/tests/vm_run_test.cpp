#include "bench/vm_run.h"

#include <gtest/gtest.h>

#include <memory>

#include "bench/pages.h"
#include "bench/speed.h"
#include "machine/transform.h"

namespace {

machine::Job job_of(std::initializer_list<machine::Move> moves) {
  machine::Job j;
  j.moves = moves;
  return j;
}

TEST(LowerBound, EachMoveAtItsSlowestAxisFullRate) {
  machine::Profile p = machine::default_profile();
  p.axes[0].max_rate = 1000;
  p.axes[1].max_rate = 500;
  p.axes[2].max_rate = 2000;
  const machine::Job j = job_of({{1000, 0, 0, machine::MoveKind::kTravel, 0},      // X: 1 s
                                 {1000, 0, 1000, machine::MoveKind::kLower, 0},    // Z: 0.5 s
                                 {2000, 1000, 1000, machine::MoveKind::kDraw, 0},  // Y wins: 2 s
                                 {2000, 1000, 0, machine::MoveKind::kLift, 0}});   // 0.5 s
  const bench::LowerBound b = bench::lower_bound(j, p);
  EXPECT_DOUBLE_EQ(b.travel_s, 1);
  EXPECT_DOUBLE_EQ(b.draw_s, 2);
  EXPECT_DOUBLE_EQ(b.z_s, 1);
  EXPECT_DOUBLE_EQ(b.total_s, 4);
}

TEST(VmRun, LookAheadIsNoSlowerThanStopAndGoAndAboveTheBound) {
  machine::Profile p = machine::default_profile();
  ink::Ink zigzag;  // a short stroke of many small segments, like handwriting
  ink::Stroke s;
  for (int i = 0; i <= 40; ++i) s.push_back({10 + 0.25 * i, 20 + 0.2 * (i % 2), 0});
  zigzag.strokes.push_back(s);
  p.firmware.planner = fw::PlannerMode::kLookAhead;
  const bench::PageTiming look = bench::time_page(zigzag, p);
  p.firmware.planner = fw::PlannerMode::kStopAndGo;
  const bench::PageTiming stop = bench::time_page(zigzag, p);
  EXPECT_LT(look.time_s, stop.time_s);
  EXPECT_GE(look.time_s, look.lower_bound_s);
  EXPECT_EQ(look.underruns, 0u);
  EXPECT_EQ(look.trace.strokes.size(), 1u);
}

// A line of real handwriting on the VM, timed with `junction` as the planner's rule.
bench::PageTiming handwriting_line(fw::JunctionRule junction, double deviation_mm,
                                   fw::PlannerMode planner = fw::PlannerMode::kLookAhead,
                                   bool rest_at_paper = false) {
  machine::Profile p = machine::default_profile();
  p.firmware.planner = planner;
  p.firmware.rest_at_paper = rest_at_paper;
  p.firmware.junction = junction;
  p.firmware.junction_deviation_mm = deviation_mm;
  for (auto& a : p.axes) a.jerk = 300;
  std::unique_ptr<synth::Engine> engine = synth::make_engine("font");
  const ink::Ink line = bench::write_a5_page(*engine, bench::tiny_text(), synth::Options{});
  return bench::time_page(line, p);
}

TEST(VmRun, NoJunctionOfAHandwritingLineExceedsTheJerk) {
  const bench::PageTiming t = handwriting_line(fw::JunctionRule::kJerk, 0.01);
  const vm::JunctionStats& j = t.junctions;
  ASSERT_GT(j.junctions, 200u);
  EXPECT_TRUE(bench::rate_jumps_within_jerk(j, machine::default_profile()))
      << bench::junctions_json(j).dump();
  EXPECT_GT(bench::max_rate_jump(j), 250.0) << "the rule lets junctions run close to the limit";
  EXPECT_GT(j.junctions - j.at_rest, j.junctions / 2) << "most junctions are taken at speed";
  EXPECT_EQ(j.rest_pen_up, 0u) << "lifts run into the travel, travel into the drop";
  EXPECT_EQ(j.rest_pen, 0u) << "the pen touches and leaves the paper at the jerk too";
  EXPECT_EQ(j.at_rest, 0u);
  EXPECT_EQ(t.underruns, 0u);
}

TEST(VmRun, WithRestAtPaperTheCarriageStopsWhereThePenMeetsThePaper) {
  const bench::PageTiming t =
      handwriting_line(fw::JunctionRule::kJerk, 0.01, fw::PlannerMode::kLookAhead, true);
  EXPECT_GT(t.junctions.rest_pen, 0u);
  EXPECT_EQ(t.junctions.at_rest, t.junctions.rest_pen) << "and nowhere else";
  EXPECT_TRUE(bench::rate_jumps_within_jerk(t.junctions, machine::default_profile()));
}

TEST(VmRun, TheMeterSeesALooserRuleJumpPastTheJerk) {
  // Junction deviation 0.05 mm makes axes jump past 300 steps/s at handwriting's corners.
  const bench::PageTiming t = handwriting_line(fw::JunctionRule::kDeviation, 0.05);
  EXPECT_GT(bench::max_rate_jump(t.junctions), 320.0);
  EXPECT_GT(t.junctions.rest_pen_up, 0u) << "under deviation every pen move meets at rest";
}

TEST(VmRun, StopAndGoTakesEveryJunctionFromRest) {
  const bench::PageTiming t =
      handwriting_line(fw::JunctionRule::kJerk, 0.01, fw::PlannerMode::kStopAndGo);
  ASSERT_GT(t.junctions.junctions, 200u);
  EXPECT_EQ(t.junctions.at_rest, t.junctions.junctions);
  EXPECT_EQ(bench::max_rate_jump(t.junctions), 0.0);
}

TEST(TraceSpeed, StretchOfAtLeastTheWindow) {
  ink::Ink t;
  t.strokes.push_back({{0, 0, 0}, {5, 0, 1}, {10, 0, 1.5}, {15, 0, 3.5}});
  EXPECT_DOUBLE_EQ(bench::max_trace_speed(t, 5), 10);  // 5 mm in 0.5 s
  EXPECT_DOUBLE_EQ(bench::max_trace_speed(t, 10), 10 / 1.5);
  EXPECT_DOUBLE_EQ(bench::max_trace_speed(t, 100), 0);
}

}  // namespace
