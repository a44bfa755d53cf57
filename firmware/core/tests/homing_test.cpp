// Homing: order Z, X, Y; back-off; zero; a switch already closed; a switch that never closes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fake_hal.h"

namespace fwtest {
namespace {

using fw::kX;
using fw::kY;
using fw::kZ;

TEST(Homing, ZThenXThenYEachBackedOffAndZeroed) {
  FakeMachine m;
  m.set_physical(kX, 60);
  m.set_physical(kY, 45);
  m.set_physical(kZ, 25);
  m.boot();
  m.next_line();
  EXPECT_EQ(m.command("HOME"), "OK ID:1 FREE:31");
  EXPECT_EQ(m.next_line(), "DONE ID:1 FREE:32");
  // Each axis ran its whole homing before the next began.
  ASSERT_FALSE(m.steps(kZ).empty());
  ASSERT_FALSE(m.steps(kX).empty());
  ASSERT_FALSE(m.steps(kY).empty());
  EXPECT_LT(m.steps(kZ).back().t_us, m.steps(kX).front().t_us);
  EXPECT_LT(m.steps(kX).back().t_us, m.steps(kY).front().t_us);
  const int backoff = m.config().axis[kX].home_backoff;
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(m.physical(a), backoff) << "switch at 0, backed off " << backoff;
    EXPECT_EQ(m.firmware().position(a), 0);
  }
  // Seek steps toward the switch, then exactly `backoff` steps away.
  const auto& x = m.steps(kX);
  int down = 0, up = 0;
  for (const StepRecord& s : x) (s.dir < 0 ? down : up) += 1;
  EXPECT_EQ(down, 60);
  EXPECT_EQ(up, backoff);
  EXPECT_TRUE(m.firmware().homed());
  EXPECT_EQ(m.firmware().state(), fw::State::kIdle);
  EXPECT_TRUE(m.faults().empty());
}

TEST(Homing, RunsAtTheHomeRate) {
  FakeMachine m;
  m.set_physical(kZ, 100);
  m.boot();
  m.next_line();
  m.home();
  const auto& z = m.steps(kZ);
  ASSERT_GT(z.size(), 10u);
  for (size_t i = 1; i < z.size(); ++i) {
    EXPECT_GE(z[i].t_us - z[i - 1].t_us, 1000000u / m.config().axis[kZ].home_rate);
  }
}

TEST(Homing, SwitchAlreadyClosedBacksOffFirst) {
  FakeMachine m;
  m.set_physical(kX, -5);  // sitting on the switch
  m.boot();
  m.next_line();
  m.home();
  ASSERT_FALSE(m.steps(kX).empty());
  EXPECT_EQ(m.steps(kX).front().dir, +1) << "first move is off the switch";
  EXPECT_EQ(m.physical(kX), m.config().axis[kX].home_backoff);
  EXPECT_EQ(m.firmware().position(kX), 0);
  EXPECT_TRUE(m.firmware().homed());
}

TEST(Homing, SwitchNeverClosingIsAnAlarmNotGrinding) {
  FakeMachine m;
  m.set_switch_at(kX, -1000000);  // broken switch
  m.boot();
  m.next_line();
  EXPECT_EQ(m.command("HOME"), "OK ID:1 FREE:31");
  EXPECT_EQ(m.command("MOVE X:10"), "OK ID:2 FREE:30");
  EXPECT_EQ(m.next_line(), "ALARM 2 homing failed, switch not found X");
  const fw::AxisConfig& ax = m.config().axis[kX];
  const int64_t travelled = 30 - m.physical(kX);
  EXPECT_LE(travelled, ax.max_position + 2 * ax.home_backoff + ax.max_position / 16 + 16);
  EXPECT_GT(travelled, ax.max_position) << "it must have tried the whole travel";
  EXPECT_EQ(m.firmware().state(), fw::State::kAlarm);
  EXPECT_FALSE(m.firmware().homed());
  EXPECT_EQ(m.firmware().queue_free(), 32) << "the queue was discarded";
  m.run_for(500000);
  EXPECT_EQ(m.pending_lines(), 0u) << "no DONE for discarded commands";
  EXPECT_EQ(m.command("MOVE X:10"), "ERR 12 alarm, send HOME");
  // Repaired: HOME clears the alarm.
  m.set_switch_at(kX, 0);
  m.set_physical(kX, 30);
  EXPECT_EQ(m.command("HOME"), "OK ID:3 FREE:31");
  EXPECT_EQ(m.next_line(), "DONE ID:3 FREE:32");
  EXPECT_EQ(m.firmware().state(), fw::State::kIdle);
  EXPECT_EQ(m.command("MOVE X:10"), "OK ID:4 FREE:31");
}

// A machine whose gears have `play` steps of backlash on every axis, with the firmware's
// compensation set to `compensation` steps, homed and then moved along X to each of `targets`.
// Returns where the carriage was (relative to the switch) after each, homing first.
std::vector<int64_t> carriage_along_x(int play, int compensation, const std::vector<int>& targets) {
  fw::Config c = fw::protocol_test_config();
  for (int a = 0; a < 3; ++a) c.axis[a].backlash = compensation;
  FakeMachine m(c);
  for (int a = 0; a < 3; ++a) {
    m.set_play(a, play);
    m.set_physical(a, 60);
  }
  m.boot();
  m.next_line();
  m.home();
  EXPECT_TRUE(m.firmware().homed());
  std::vector<int64_t> out = {m.carriage(kX)};
  for (int t : targets) {
    EXPECT_EQ(m.command("MOVE X:" + std::to_string(t)).rfind("OK", 0), 0u);
    m.wait_done(1);
    EXPECT_EQ(m.firmware().position(kX), t);
    out.push_back(m.carriage(kX));
  }
  EXPECT_TRUE(m.faults().empty());
  return out;
}

TEST(Homing, WithCompensationTheBackoffAlsoCrossesThePlay) {
  fw::Config c = fw::protocol_test_config();
  for (int a = 0; a < 3; ++a) c.axis[a].backlash = 7;
  FakeMachine m(c);
  for (int a = 0; a < 3; ++a) {
    m.set_play(a, 7);
    m.set_physical(a, 40);
  }
  m.boot();
  m.next_line();
  m.home();
  const int backoff = c.axis[kX].home_backoff;
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(m.carriage(a), backoff) << "the carriage itself is backed off, not only the motor";
    EXPECT_EQ(m.physical(a), backoff + 7) << "the motor is ahead by the play, taken up away";
    EXPECT_EQ(m.firmware().position(a), 0);
    int up = 0;
    for (const StepRecord& s : m.steps(a)) up += s.dir > 0 ? 1 : 0;
    EXPECT_EQ(up, backoff + 7) << a;
  }
}

TEST(Homing, CompensatedMovesPutTheCarriageOnTargetBothWays) {
  // Forward, backward (a reversal), backward again, forward (a reversal): with the play known,
  // the carriage is at the target every time, measured from the homing's origin.
  const int backoff = fw::protocol_test_config().axis[kX].home_backoff;
  const std::vector<int> targets = {100, 50, 20, 80};
  const std::vector<int64_t> at = carriage_along_x(7, 7, targets);
  ASSERT_EQ(at.size(), targets.size() + 1);
  EXPECT_EQ(at[0], backoff);
  for (size_t i = 0; i < targets.size(); ++i) EXPECT_EQ(at[i + 1], targets[i] + backoff) << i;
}

TEST(Homing, WithoutCompensationTheCarriageLagsByThePlayGoingForward) {
  // The firmware does not know the play: the back-off's first steps cross it unseen, so moving
  // away from the switch the carriage is the play short of the target, and exact coming back.
  const int backoff = fw::protocol_test_config().axis[kX].home_backoff;
  const std::vector<int64_t> at = carriage_along_x(7, 0, {100, 50, 80});
  ASSERT_EQ(at.size(), 4u);
  EXPECT_EQ(at[0], backoff - 7);
  EXPECT_EQ(at[1], 100 + backoff - 7);
  EXPECT_EQ(at[2], 50 + backoff);
  EXPECT_EQ(at[3], 80 + backoff - 7);
}

TEST(Homing, SwitchStuckClosedIsAnAlarm) {
  FakeMachine m;
  m.force_switch(kY, 1);
  m.boot();
  m.next_line();
  m.send("HOME");
  EXPECT_EQ(m.next_line(), "OK ID:1 FREE:31");
  EXPECT_EQ(m.next_line(), "ALARM 3 homing failed, switch stuck Y");
  EXPECT_FALSE(m.firmware().homed());
}

// The skipped-step check: a HOME on a homed machine says, before its DONE, how far from its count
// each switch was found. Nothing lost: 0. A carriage that is not where the count says: the
// difference, in steps (positive: nearer the switch than believed).
TEST(Homing, AHomeOnAHomedMachineReportsTheDriftOfEachAxis) {
  FakeMachine m;
  m.set_physical(kX, 30);
  m.boot();
  m.next_line();
  EXPECT_EQ(m.command("HOME"), "OK ID:1 FREE:31");
  EXPECT_EQ(m.next_line(), "DONE ID:1 FREE:32") << "power-on: nothing to compare with";
  EXPECT_EQ(m.command("MOVE X:50 Y:20 Z:10"), "OK ID:2 FREE:31");
  m.wait_done(1);
  EXPECT_EQ(m.command("HOME"), "OK ID:3 FREE:31");
  EXPECT_EQ(m.next_line(), "DRIFT ID:3 X:0 Y:0 Z:0");
  EXPECT_EQ(m.next_line(), "DONE ID:3 FREE:32");

  EXPECT_EQ(m.command("MOVE X:50 Y:20"), "OK ID:4 FREE:31");
  m.wait_done(1);
  m.set_physical(kX, m.physical(kX) + 7);  // pushed 7 steps away from the switch
  m.set_physical(kY, m.physical(kY) - 3);  // 3 steps lost moving away from it
  EXPECT_EQ(m.command("HOME"), "OK ID:5 FREE:31");
  EXPECT_EQ(m.next_line(), "DRIFT ID:5 X:-7 Y:3 Z:0");
  EXPECT_EQ(m.next_line(), "DONE ID:5 FREE:32");

  // After MOTORS OFF the position is unknown: the next HOME has nothing to compare.
  EXPECT_EQ(m.command("MOTORS OFF"), "OK ID:6 FREE:31");
  m.wait_done(1);
  EXPECT_EQ(m.command("HOME"), "OK ID:7 FREE:31");
  EXPECT_EQ(m.next_line(), "DONE ID:7 FREE:32");
}

}  // namespace
}  // namespace fwtest
