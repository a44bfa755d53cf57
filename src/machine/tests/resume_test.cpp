#include "machine/resume.h"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

#include "machine/transform.h"

namespace {

using machine::Move;
using machine::MoveKind;

// Two strokes, the second with a flex-compensated Z that differs along it, so a wrong Z shows.
machine::Job hand_made_job() {
  machine::Job job;
  job.strokes = 2;
  job.moves = {
      {100, 200, 80, MoveKind::kTravel, 0}, {100, 200, 104, MoveKind::kLower, 0},
      {150, 210, 104, MoveKind::kDraw, 0},  {180, 260, 105, MoveKind::kDraw, 0},
      {180, 260, 80, MoveKind::kLift, 0},   {400, 300, 80, MoveKind::kTravel, 1},
      {400, 300, 106, MoveKind::kLower, 1}, {420, 300, 107, MoveKind::kDraw, 1},
      {440, 310, 108, MoveKind::kDraw, 1},  {440, 310, 80, MoveKind::kLift, 1},
  };
  return job;
}
constexpr int32_t kUp = 80;

std::array<int32_t, 3> xyz(const Move& m) {
  return {m.x, m.y, m.z};
}

// What a pen on paper leaves: the XY segments moved with the pen down at both ends, and the points
// where it touched down. "Down" is below the safe height (Z counts downward from home).
struct Marks {
  std::vector<std::array<int32_t, 4>> segments;
  std::vector<std::array<int32_t, 3>> touches;
};

Marks marks(const std::vector<Move>& moves, int32_t up, size_t from = 0) {
  Marks out;
  Move at{0, 0, 0, MoveKind::kTravel, 0};  // homed
  for (size_t i = 0; i < moves.size(); ++i) {
    const Move& m = moves[i];
    if (i >= from) {
      if (at.z > up && m.z > up && (at.x != m.x || at.y != m.y)) {
        out.segments.push_back({at.x, at.y, m.x, m.y});
      }
      if (at.z <= up && m.z > up) out.touches.push_back({m.x, m.y, m.z});
      // The pen never moves across the paper while it goes down or comes up.
      if ((at.z <= up) != (m.z <= up)) {
        EXPECT_TRUE(at.x == m.x && at.y == m.y) << "move " << i << " lowers or lifts while moving";
      }
    }
    at = m;
  }
  return out;
}

TEST(Resume, MidDrawTravelsUpThenLowersToTheSameZ) {
  const machine::Job job = hand_made_job();
  // Moves 0..7 done; move 8 (a draw from (420,300) at Z 107) was in progress.
  const machine::ResumePlan plan = machine::plan_resume(job, 8, kUp);
  ASSERT_EQ(plan.prefix, 2u);
  ASSERT_EQ(plan.job.moves.size(), 4u);
  const Move& up = plan.job.moves[0];
  EXPECT_EQ(up.kind, MoveKind::kTravel);
  EXPECT_EQ(xyz(up), xyz({420, 300, kUp, MoveKind::kTravel, 1}));
  const Move& down = plan.job.moves[1];
  EXPECT_EQ(down.kind, MoveKind::kLower);
  EXPECT_EQ(xyz(down), xyz({420, 300, 107, MoveKind::kLower, 1}));
  EXPECT_EQ(plan.job.moves[2].x, 440);
  EXPECT_EQ(plan.job.moves[3].kind, MoveKind::kLift);
  EXPECT_EQ(plan.job.strokes, job.strokes);
  EXPECT_EQ(plan.original_done(0), 8u);
  EXPECT_EQ(plan.original_done(2), 8u);
  EXPECT_EQ(plan.original_done(4), job.moves.size());
}

TEST(Resume, BeforeATravelOrAtTheStartSendsTheRestAsItIs) {
  const machine::Job job = hand_made_job();
  for (size_t first : {size_t{0}, size_t{5}}) {
    const machine::ResumePlan plan = machine::plan_resume(job, first, kUp);
    EXPECT_EQ(plan.prefix, 0u);
    ASSERT_EQ(plan.job.moves.size(), job.moves.size() - first);
    EXPECT_EQ(plan.job.moves[0].kind, MoveKind::kTravel);
  }
  EXPECT_TRUE(machine::plan_resume(job, job.moves.size(), kUp).job.moves.empty());
  EXPECT_THROW(machine::plan_resume(job, job.moves.size() + 1, kUp), std::invalid_argument);
}

TEST(Resume, ALiftInProgressIsFinishedByTheSafeTravelAndNotRedrawn) {
  const machine::Job job = hand_made_job();
  const machine::ResumePlan plan = machine::plan_resume(job, 4, kUp);
  ASSERT_EQ(plan.prefix, 1u);
  EXPECT_EQ(plan.resumed, 5u);
  EXPECT_EQ(plan.job.moves[0].z, kUp);
  EXPECT_EQ(plan.job.moves[0].x, 180);
  EXPECT_EQ(plan.job.moves[1].kind, MoveKind::kTravel);  // on to the second stroke
  EXPECT_EQ(plan.original_done(1), 5u);
  EXPECT_TRUE(marks(plan.job.moves, kUp).touches.size() ==
              1u);  // only the second stroke's lowering
}

// For every place the job can stop: the resumed job draws exactly the segments the original had
// left to draw, in order (nothing skipped, nothing extra), touching down only where the original
// was on the paper, and it accounts for every original move.
// `up`: the safe height for plan_resume; `paper`: Z above which the pen is on the paper (a ramped
// travel flies below the safe height, above the paper).
void check_every_stop(const machine::Job& job, int32_t up, int32_t paper) {
  const Marks whole = marks(job.moves, paper);
  for (size_t first = 0; first <= job.moves.size(); ++first) {
    SCOPED_TRACE("first move not completed: " + std::to_string(first));
    const machine::ResumePlan plan = machine::plan_resume(job, first, up);
    const Marks resumed = marks(plan.job.moves, paper);
    const Marks rest = marks(job.moves, paper, first);
    EXPECT_EQ(resumed.segments, rest.segments);
    for (const auto& t : resumed.touches) {
      bool on_paper = false;  // a touch-down of the original, or a point it drew through at that Z
      for (const Move& m : job.moves) on_paper |= m.x == t[0] && m.y == t[1] && m.z == t[2];
      EXPECT_TRUE(on_paper) << "touches down at " << t[0] << "," << t[1] << " Z " << t[2];
    }
    EXPECT_LE(resumed.touches.size(), whole.touches.size() + 1);
    if (!plan.job.moves.empty()) {
      EXPECT_LE(plan.job.moves[0].z, paper) << "the first move is pen-up";
    }
    EXPECT_EQ(plan.original_done(plan.job.moves.size()), job.moves.size());
  }
}

TEST(Resume, EveryStopOfAHandMadeJob) {
  check_every_stop(hand_made_job(), kUp, kUp);
}

TEST(Resume, EveryStopOfATransformedPage) {
  const machine::Profile profile = machine::default_profile();
  machine::Transform t(profile);
  ink::Ink page;
  page.strokes = {{{10, 20, 0}, {12, 21, 0}, {13, 25, 0}, {9, 26, 0}},
                  {{40, 30, 0}, {41, 30, 0}},
                  {{41, 30, 0}, {60, 80, 0}}};
  const machine::Job job = t.build_job(page);
  ASSERT_GT(job.moves.size(), 10u);
  const int32_t up = t.z_steps(profile.pen.up_z_mm);
  check_every_stop(job, up, t.z_steps(profile.pen.contact_z_mm) - 1);
}

}  // namespace
