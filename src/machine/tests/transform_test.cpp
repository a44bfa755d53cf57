#include "machine/transform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using machine::MoveKind;

machine::Profile paper_machine() {
  return machine::default_profile();
}

TEST(Transform, KnownPagePointsToKnownSteps) {
  machine::Transform t(paper_machine());
  // 339.6477 steps/mm, page offset (6, 5) mm.
  EXPECT_EQ(t.x_steps(0), 2038);   // 2037.886
  EXPECT_EQ(t.y_steps(0), 1698);   // 1698.239
  EXPECT_EQ(t.x_steps(10), 5434);  // 5434.364
  EXPECT_EQ(t.y_steps(20), 8491);  // 8491.193
  EXPECT_EQ(t.z_steps(8.0), 2717);
}

TEST(Transform, RoundingDoesNotDrift) {
  machine::Profile p = paper_machine();
  machine::Transform t(p);
  const double spm = p.axes[0].steps_per_mm();
  // 2000 steps of 0.07 mm: each target is the nearest step to its own absolute position.
  for (int i = 0; i <= 2000; ++i) {
    const double x = i * 0.07;
    const double exact = (x + p.page_offset_x_mm) * spm;
    EXPECT_LE(std::fabs(t.x_steps(x) - exact), 0.5 + 1e-9) << "at " << x << " mm";
  }
}

TEST(Transform, ZCompensationIsTheReluAtChosenPoints) {
  machine::Transform t(paper_machine());
  // Machine (16, 25): inside both dead zones (40 mm, 60 mm) -> only the down height.
  EXPECT_DOUBLE_EQ(t.pen_down_z_mm(10, 20), 10.4);
  // Machine (56, 15): 16 mm beyond the X dead zone -> 0.004 * 16.
  EXPECT_NEAR(t.pen_down_z_mm(50, 10), 10.464, 1e-12);
  // Machine (106, 105): 0.004 * 66 + 0.004 * 45.
  EXPECT_NEAR(t.pen_down_z_mm(100, 100), 10.844, 1e-12);
  machine::Transform off(paper_machine(), {2.0, false});
  EXPECT_DOUBLE_EQ(off.pen_down_z_mm(100, 100), 10.4);
}

machine::TransformOptions flat_lifts() {
  machine::TransformOptions o;
  o.ramp_travel = false;
  return o;
}

TEST(Transform, StrokesBecomeTravelLowerDrawLift) {
  machine::Transform t(paper_machine(), flat_lifts());
  ink::Ink page;
  page.strokes = {{{10, 20, 0}, {11, 20, 0}}, {{30, 20, 0}}};
  machine::Job job = t.build_job(page);
  ASSERT_EQ(job.strokes, 2u);
  std::vector<MoveKind> kinds;
  for (const auto& m : job.moves) kinds.push_back(m.kind);
  const std::vector<MoveKind> expected = {MoveKind::kTravel, MoveKind::kLower,  MoveKind::kDraw,
                                          MoveKind::kLift,   MoveKind::kTravel, MoveKind::kLower,
                                          MoveKind::kLift};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(job.moves[0].z, t.z_steps(8.0));  // travel with the pen up
  EXPECT_EQ(job.moves[1].x, job.moves[0].x);  // lowering moves Z only
  EXPECT_EQ(job.moves[1].z, t.z_steps(10.4));
  EXPECT_EQ(job.moves[2].x, t.x_steps(11));
  EXPECT_EQ(job.moves[3].z, t.z_steps(8.0));
  EXPECT_EQ(job.moves[4].stroke, 1);
  machine::JobSummary s = job.summary();
  EXPECT_NEAR(s.pen_down_mm, 1.0, 0.01);
  EXPECT_NEAR(s.travel_mm, std::hypot(16, 25) + 19, 0.01);
}

// Ramped travel (the default): a lift goes only lift_clearance_mm above the paper, the travel
// climbs to the up height and comes down again at no more than kTravelSlope, and a short hop
// between letters stays low.
TEST(Transform, RampedTravelLiftsOnlyToTheClearanceAndClimbsOnTheWay) {
  const machine::Profile p = paper_machine();  // contact 10.0, down 10.4, up 8.0, clearance 0.5
  machine::Transform t(p);
  ink::Ink page;
  // Machine X 16..36, Y 25: inside the dead zones, so the paper is at 10.0 everywhere here.
  page.strokes = {{{10, 20, 0}, {11, 20, 0}}, {{30, 20, 0}, {31, 20, 0}}, {{32, 20, 0}}};
  const machine::Job job = t.build_job(page);
  std::vector<MoveKind> kinds;
  for (const auto& m : job.moves) kinds.push_back(m.kind);
  const std::vector<MoveKind> expected = {
      MoveKind::kTravel, MoveKind::kTravel, MoveKind::kLower,  MoveKind::kDraw,    // from home
      MoveKind::kLift,   MoveKind::kTravel, MoveKind::kTravel, MoveKind::kTravel,  // 19 mm
      MoveKind::kLower,  MoveKind::kDraw,   MoveKind::kLift,   MoveKind::kTravel,  // 1 mm hop
      MoveKind::kTravel, MoveKind::kLower,  MoveKind::kLift};
  ASSERT_EQ(kinds, expected);
  const int32_t clear = t.z_steps(9.5), up = t.z_steps(8.0);
  EXPECT_EQ(job.moves[4].z, clear) << "the lift stops 0.5 mm above the paper";
  EXPECT_EQ(job.moves[4].x, job.moves[3].x) << "and moves Z only";
  // The 19 mm travel: up to 8.0 over the first 3 mm, level, down to 9.5 over the last 3 mm.
  EXPECT_EQ(job.moves[5].z, up);
  EXPECT_EQ(job.moves[5].x, t.x_steps(14));
  EXPECT_EQ(job.moves[6].z, up);
  EXPECT_EQ(job.moves[6].x, t.x_steps(27));
  EXPECT_EQ(job.moves[7].z, clear);
  EXPECT_EQ(job.moves[7].x, t.x_steps(30));
  // The 1 mm hop: a triangle whose peak is 0.25 mm higher, half way.
  EXPECT_EQ(job.moves[11].z, t.z_steps(9.25));
  EXPECT_EQ(job.moves[11].x, t.x_steps(31.5));
  EXPECT_EQ(job.moves[12].z, clear);
  // On every travel Z moves no more steps than the longer of X and Y: the climb costs no time.
  for (size_t i = 5; i < job.moves.size(); ++i) {
    if (job.moves[i].kind != MoveKind::kTravel) continue;
    const machine::Move &a = job.moves[i - 1], &b = job.moves[i];
    EXPECT_LE(std::abs(b.z - a.z), std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) + 1) << i;
  }
}

TEST(Transform, RampedClearanceFollowsTheFlexButStaysAboveTheContactHeight) {
  machine::Transform t(paper_machine());
  EXPECT_DOUBLE_EQ(t.pen_clear_z_mm(10, 20), 9.5);
  // Machine (56, 15): the flex puts the paper 0.064 mm lower, and the lift stops that much lower.
  EXPECT_NEAR(t.pen_clear_z_mm(50, 10), 9.564, 1e-12);
  EXPECT_NEAR(t.pen_clear_z_mm(100, 100), 9.944, 1e-12);  // machine (106, 105): 0.444 lower
  // Machine (136, 135): 0.684 mm lower; the lift stops 0.05 mm short of contact_z_mm (10.0), so a
  // reader of the G-code tells the travel from drawing, and the pen clears the paper by 0.734.
  EXPECT_DOUBLE_EQ(t.pen_clear_z_mm(130, 130), 9.95);
  // Never higher than the up height, nor with ramping off or no clearance.
  machine::Profile p = paper_machine();
  p.pen.up_z_mm = 9.8;
  EXPECT_DOUBLE_EQ(machine::Transform(p).pen_clear_z_mm(10, 20), 9.8);
  EXPECT_DOUBLE_EQ(machine::Transform(paper_machine(), flat_lifts()).pen_clear_z_mm(10, 20), 8.0);
  p = paper_machine();
  p.pen.lift_clearance_mm = 0;
  EXPECT_DOUBLE_EQ(machine::Transform(p).pen_clear_z_mm(10, 20), 8.0);
}

TEST(Transform, LongSegmentsAreCutSoZFollowsThePen) {
  machine::Transform t(paper_machine());
  ink::Ink page;
  page.strokes = {{{30, 10, 0}, {130, 10, 0}}};  // 100 mm across the X dead-zone edge
  machine::Job job = t.build_job(page);
  int draws = 0;
  int32_t last_z = 0;
  for (const auto& m : job.moves) {
    if (m.kind != MoveKind::kDraw) continue;
    ++draws;
    EXPECT_GE(m.z, last_z) << "Z compensation must grow away from the screws";
    last_z = m.z;
  }
  EXPECT_EQ(draws, 50);
  EXPECT_EQ(last_z, t.z_steps(t.pen_down_z_mm(130, 10)));
  EXPECT_GT(last_z, t.z_steps(10.4));
}

TEST(Transform, RefusesAJobLeavingTheTravelNamingThePoint) {
  machine::Transform t(paper_machine());
  ink::Ink page;
  page.strokes = {{{10, 10, 0}, {20, 10, 0}}, {{100, 10, 0}, {170, 12.5, 0}}};
  try {
    t.build_job(page);
    FAIL() << "a point beyond the 160 mm X travel was accepted";
  } catch (const machine::BoundsError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.stroke, 1);
    EXPECT_NE(msg.find("stroke 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("X travel"), std::string::npos) << msg;
    EXPECT_NE(msg.find("X:"), std::string::npos) << msg;
    EXPECT_GT(e.page_x_mm, 154.0);  // the first cut point past 160 - 6 mm
  }
  ink::Ink negative;
  negative.strokes = {{{-7, 10, 0}}};
  EXPECT_THROW(t.build_job(negative), machine::BoundsError);
  ink::Ink nan;
  nan.strokes = {{{NAN, 10, 0}}};
  EXPECT_THROW(t.build_job(nan), std::invalid_argument);
}

}  // namespace
