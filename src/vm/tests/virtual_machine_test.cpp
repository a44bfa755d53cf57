#include "vm/virtual_machine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/core/firmware.h"
#include "vm/faults.h"
#include "vm_driver.h"

namespace {

using Figure = std::vector<std::vector<std::pair<double, double>>>;

vm::VmOptions default_options() {
  vm::VmOptions o;
  o.profile = machine::default_profile();
  return o;
}

// A MOVE to paper (x, y) in mm with the pen down or up, in the profile's steps, with the flex
// compensated so that the pen presses equally everywhere.
std::string move_to(const machine::Profile& p, double x, double y, bool down) {
  const double mx = x + p.page_offset_x_mm, my = y + p.page_offset_y_mm;
  const double z = down ? p.pen.down_z_mm + p.z_compensation.offset_at(mx, my) : p.pen.up_z_mm;
  return "MOVE X:" + std::to_string(std::lround(mx * p.axes[0].steps_per_mm())) +
         " Y:" + std::to_string(std::lround(my * p.axes[1].steps_per_mm())) +
         " Z:" + std::to_string(std::lround(z * p.axes[2].steps_per_mm()));
}

// The MOVEs that draw `path` with the pen down, from a pen-up travel to its start to the lift at
// its end; `and_back`: then back along it to its start before the lift.
std::vector<std::string> drawing_moves(const machine::Profile& p,
                                       const std::vector<std::pair<double, double>>& path,
                                       bool and_back = false) {
  std::vector<std::string> moves = {move_to(p, path[0].first, path[0].second, false),
                                    move_to(p, path[0].first, path[0].second, true)};
  for (size_t i = 1; i < path.size(); ++i)
    moves.push_back(move_to(p, path[i].first, path[i].second, true));
  if (and_back)
    for (size_t i = path.size() - 1; i-- > 0;)
      moves.push_back(move_to(p, path[i].first, path[i].second, true));
  const auto& end = and_back ? path.front() : path.back();
  moves.push_back(move_to(p, end.first, end.second, false));
  return moves;
}

// The drawn stroke is the figure within `tolerance`: no point further from it, and every vertex
// reached.
void expect_traces(const ink::Stroke& drawn, const Figure& figure, double tolerance) {
  for (const ink::Point& pt : drawn) {
    EXPECT_LE(vmtest::figure_distance(pt.x, pt.y, figure), tolerance) << pt.x << "," << pt.y;
  }
  for (const auto& path : figure)
    for (const auto& corner : path) {
      double nearest = INFINITY;
      for (const ink::Point& pt : drawn)
        nearest = std::fmin(nearest, std::hypot(pt.x - corner.first, pt.y - corner.second));
      EXPECT_LE(nearest, tolerance) << corner.first << "," << corner.second;
    }
}

TEST(VirtualMachine, BootsWithTheBannerAndHomes) {
  vm::VirtualMachine machine(default_options());
  vmtest::Driver host(machine);
  EXPECT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
  EXPECT_EQ(machine.mechanism().position_mm(0), 80);  // mid-travel: homing has work to do
  EXPECT_EQ(host.command("HOME").rfind("OK ID:1", 0), 0u);
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "") << "simulated " << machine.now_us() * 1e-6 << " s";
  EXPECT_TRUE(machine.firmware().homed());
  // The back-off lands the carriage at 0 less the gear play it had to take up.
  for (int a = 0; a < 3; ++a) {
    const machine::AxisProfile& ap = machine.options().profile.axes[a];
    EXPECT_NEAR(machine.mechanism().position_mm(a), -ap.backlash_mm, 1.5 / ap.steps_per_mm()) << a;
    EXPECT_FALSE(machine.mechanism().limit_closed(a));
  }
  const vm::VmStats s = machine.stats();
  for (int a = 0; a < 3; ++a) EXPECT_EQ(s.mechanism.axes[a].illegal_transitions, 0u) << a;
  EXPECT_TRUE(machine.trace().strokes.empty());  // homing lifts the pen first: nothing drawn
}

TEST(VirtualMachine, SkipsOnlyTimeInWhichNothingCanHappen) {
  vm::VmOptions o = default_options();
  o.faults.reset_at_s = {400};
  vm::VirtualMachine machine(o);
  vmtest::Driver host(machine);
  ASSERT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
  // A move in progress, then its DONE not yet reported: not quiet.
  host.send("HOME");
  machine.run_until(machine.now_us() + 1000);
  EXPECT_FALSE(machine.skip_quiet_until(machine.now_us() + 1000000));
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  // Quiet: the clock jumps, and what happens next is as if it had polled through the wait.
  const uint64_t polls = machine.stats().polls;
  const uint64_t t = machine.now_us() + 60 * 1000000ull;
  EXPECT_TRUE(machine.skip_quiet_until(t));
  EXPECT_EQ(machine.now_us(), t);
  EXPECT_EQ(machine.stats().polls, polls);
  EXPECT_EQ(host.command("STATUS").rfind("STATUS IDLE", 0), 0u);
  EXPECT_EQ(host.next_line().rfind("OK", 0), 0u);
  // A byte waiting: not quiet until the firmware has read it.
  machine.feed("ST");
  EXPECT_FALSE(machine.skip_quiet_until(machine.now_us() + 1000000));
  machine.feed("ATUS\n");
  EXPECT_EQ(host.next_line().rfind("STATUS IDLE", 0), 0u);
  EXPECT_EQ(host.next_line().rfind("OK", 0), 0u);
  // Never past a fault: the skip stops at the reset, which then happens.
  EXPECT_TRUE(machine.skip_quiet_until(500 * 1000000ull));
  EXPECT_EQ(machine.now_us(), 400 * 1000000ull);
  EXPECT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
  EXPECT_EQ(machine.stats().resets, 1u);
}

// Placed by move number, a reset strikes as the firmware finishes that motion (HOME is the first),
// before it reports it: the carriage is at that move's end and its DONE never comes.
TEST(VirtualMachine, AResetAfterAMoveStrikesAsThatMoveEnds) {
  vm::VmOptions o = default_options();
  o.faults = vm::parse_faults("reset-after-move=3");
  vm::VirtualMachine machine(o);
  const machine::Profile& p = machine.options().profile;
  vmtest::Driver host(machine);
  ASSERT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  for (const std::string& m :
       {move_to(p, 20, 20, false), move_to(p, 30, 20, false), move_to(p, 40, 20, false)}) {
    ASSERT_EQ(host.command(m).rfind("OK ID:", 0), 0u) << m;
  }
  ASSERT_NE(host.wait_for("DONE ID:2", 60), "");
  EXPECT_EQ(host.wait_for("READY PENSCRIPT", 60).rfind("READY PENSCRIPT", 0), 0u);
  for (const std::string& l : host.skipped) EXPECT_EQ(l.rfind("DONE", 0), std::string::npos) << l;
  EXPECT_EQ(machine.stats().resets, 1u);
  EXPECT_NEAR(machine.mechanism().position_mm(0), 30 + p.page_offset_x_mm,
              p.axes[0].backlash_mm + 1 / p.axes[0].steps_per_mm());
  EXPECT_FALSE(machine.link_closed());
  // Once only: the motions after it run on.
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  EXPECT_EQ(machine.stats().resets, 1u);
}

TEST(VirtualMachine, ACloseAfterAMovePullsTheCableAsThatMoveEnds) {
  vm::VmOptions o = default_options();
  o.faults = vm::parse_faults("close-after-move=1");
  vm::VirtualMachine machine(o);
  vmtest::Driver host(machine);
  ASSERT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
  host.command("HOME");
  EXPECT_EQ(host.wait_for("DONE ID:1", 120), "");
  EXPECT_TRUE(machine.link_closed());
  EXPECT_EQ(machine.stats().resets, 1u);
}

TEST(VirtualMachine, DrawsASquareWithinAStepAndTheBacklash) {
  vm::VirtualMachine machine(default_options());
  const machine::Profile& p = machine.options().profile;
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  const Figure square = {{{20, 20}, {40, 20}, {40, 40}, {20, 40}, {20, 20}}};
  for (const std::string& m : drawing_moves(p, square[0]))
    ASSERT_EQ(host.command(m).rfind("OK ID:", 0), 0u) << m;
  ASSERT_TRUE(machine.run_until_idle(120000000));

  const ink::Ink trace = machine.trace();
  ASSERT_EQ(trace.strokes.size(), 1u);
  const double step = 1 / p.axes[0].steps_per_mm();
  const double tolerance = std::hypot(step + p.axes[0].backlash_mm, step + p.axes[1].backlash_mm);
  expect_traces(trace.strokes[0], square, tolerance);  // and the whole square: every corner
  EXPECT_NEAR(ink::pen_down_length(trace), 80, 4 * tolerance);
  const vm::VmStats s = machine.stats();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(s.mechanism.axes[a].illegal_transitions, 0u) << a;
    EXPECT_EQ(s.mechanism.axes[a].blocked_steps, 0u) << a;
    EXPECT_LE(s.mechanism.axes[a].max_step_rate, p.axes[a].max_rate * 1.05) << a;
  }
  EXPECT_GT(s.mechanism.axes[0].steps_forward, 20 * p.axes[0].steps_per_mm());
}

TEST(VirtualMachine, TheJunctionMeterReadsTheRateJumpsAtCorners) {
  vm::VmOptions o = default_options();
  o.profile.firmware.junction = fw::JunctionRule::kJerk;
  for (auto& a : o.profile.axes) a.jerk = 300;
  vm::VirtualMachine machine(o);
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  machine.clear_junctions();
  // A slant, then +X (a 27 degree turn: Y's rate jumps by the jerk), then +Y (90 degrees: X
  // and Y both jump by the jerk).
  for (const char* m : {"MOVE X:1000 Y:500", "MOVE X:2000 Y:500", "MOVE X:2000 Y:2000"}) {
    ASSERT_EQ(host.command(m).rfind("OK ID:", 0), 0u) << m;
  }
  ASSERT_TRUE(machine.run_until_idle(120000000));
  const vm::JunctionStats j = machine.stats().junctions;
  EXPECT_EQ(j.junctions, 2u) << "the first move after HOME starts from rest: no junction";
  EXPECT_EQ(j.at_rest, 0u);
  EXPECT_NEAR(j.max_rate_jump[0], 300, 3);
  EXPECT_NEAR(j.max_rate_jump[1], 300, 3);
  EXPECT_LE(j.max_rate_jump[0], 300.3);
  EXPECT_EQ(j.max_rate_jump[2], 0);
  EXPECT_EQ(j.by_turn[static_cast<int>(vm::Turn::kGentle)], 1u);
  EXPECT_EQ(j.by_turn[static_cast<int>(vm::Turn::kCorner)], 1u);
}

TEST(VirtualMachine, WithCompensationHomingPutsTheCarriageAtZero) {
  // The firmware knows the play: its back-off crosses it first, so the carriage itself (not only
  // the motor) ends where the firmware's 0 is, within the step at which the switch closed.
  vm::VmOptions o = default_options();
  o.compensate_backlash = true;
  vm::VirtualMachine machine(o);
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  for (int a = 0; a < 3; ++a) {
    const machine::AxisProfile& ap = machine.options().profile.axes[a];
    ASSERT_GT(ap.backlash_mm, 10 / ap.steps_per_mm()) << "the test needs a play to see";
    EXPECT_NEAR(machine.mechanism().position_mm(a), 0, 1.5 / ap.steps_per_mm()) << a;
  }
}

TEST(VirtualMachine, WithCompensationASquareBothWaysRoundIsWithinSteps) {
  // Round one way, then back the other: every side is drawn after a reversal of one axis. With
  // compensation and the homing that knows the play, the whole trace is within the step rounding
  // of the figure, with no backlash in the tolerance and no shift of the page.
  vm::VmOptions o = default_options();
  o.compensate_backlash = true;
  vm::VirtualMachine machine(o);
  const machine::Profile& p = machine.options().profile;
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  const Figure square = {{{20, 20}, {30, 20}, {30, 30}, {20, 30}, {20, 20}}};
  for (const std::string& m : drawing_moves(p, square[0], true))
    ASSERT_EQ(host.command(m).rfind("OK ID:", 0), 0u) << m;
  ASSERT_TRUE(machine.run_until_idle(120000000));
  const ink::Ink trace = machine.trace();
  ASSERT_EQ(trace.strokes.size(), 1u);
  const double step = 1 / p.axes[0].steps_per_mm();
  ASSERT_GT(p.axes[0].backlash_mm, 10 * step);
  const double tolerance = std::hypot(2 * step, 2 * step);
  expect_traces(trace.strokes[0], square, tolerance);
}

TEST(VirtualMachine, ResetLosesThePositionAndSaysHelloAgain) {
  vm::VirtualMachine machine(default_options());
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  machine.reset();
  EXPECT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
  EXPECT_FALSE(machine.firmware().homed());
  EXPECT_EQ(host.command("MOVE X:100").rfind("ERR", 0), 0u);  // not homed
  EXPECT_EQ(machine.stats().resets, 1u);
}

TEST(VirtualMachine, ScheduledResetFaultHappensOnTime) {
  vm::VmOptions o = default_options();
  o.faults = vm::parse_faults("reset-at=0.5");
  vm::VirtualMachine machine(o);
  vmtest::Driver host(machine);
  host.next_line();
  machine.run_until(400000);
  EXPECT_EQ(machine.stats().resets, 0u);
  machine.run_until(600000);
  EXPECT_EQ(machine.stats().resets, 1u);
  EXPECT_EQ(host.next_line().rfind("READY PENSCRIPT", 0), 0u);
}

TEST(VirtualMachine, ASwitchClosingMidMoveRaisesAnAlarm) {
  vm::VmOptions o = default_options();
  o.faults = vm::parse_faults("switch-at=x@60");
  o.start_mm = {5, 5, 2};  // near home: homing is over well before 60 s
  vm::VirtualMachine machine(o);
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 59), "");
  ASSERT_LT(machine.now_us(), 59000000u);
  machine.run_until(59000000);
  host.command("MOVE X:30000");  // about 90 s of travel: still moving at 60 s
  EXPECT_NE(host.wait_for("ALARM", 10), "");
  EXPECT_EQ(machine.firmware().state(), fw::State::kAlarm);
}

TEST(VirtualMachine, ByteFaultsAreSeededAndCounted) {
  auto run = [](uint64_t seed) {
    vm::VmOptions o = default_options();
    o.faults = vm::parse_faults("drop=0.2,corrupt=0.2,dup=0.2,seed=" + std::to_string(seed));
    vm::VirtualMachine machine(o);
    machine.run_until(1000);
    std::string out = machine.take_output();
    for (int i = 0; i < 20; ++i) machine.feed("STATUS\n");
    machine.run_until(2000000);
    return std::make_pair(out + machine.take_output(), machine.stats());
  };
  const auto a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a.first, b.first);
  EXPECT_NE(a.first, c.first);
  EXPECT_GT(a.second.bytes_dropped, 0u);
  EXPECT_GT(a.second.bytes_corrupted, 0u);
  EXPECT_GT(a.second.bytes_duplicated, 0u);
}

TEST(VirtualMachine, SimulatesEventsNotTicks) {
  // Not a timing assert: a long move must simply be simulated as events, not ticked through.
  vm::VirtualMachine machine(default_options());
  vmtest::Driver host(machine);
  host.next_line();
  host.command("HOME");
  ASSERT_NE(host.wait_for("DONE ID:1", 120), "");
  host.command("MOVE X:40000 Y:60000");
  ASSERT_TRUE(machine.run_until_idle(600000000));
  const vm::VmStats s = machine.stats();
  EXPECT_GT(s.now_us, 50000000u);
  // About one service call per step plus one every 1 ms at rest, and one poll per 250 us.
  EXPECT_LT(
      s.services,
      3 * (s.mechanism.axes[0].steps_forward + s.mechanism.axes[1].steps_forward) + s.now_us / 900);
  EXPECT_LT(s.polls, s.now_us / 200);
}

}  // namespace
