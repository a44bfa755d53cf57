// Every command's reply, queue accounting and the output path under a slow serial port.
#include <gtest/gtest.h>

#include "fake_hal.h"

namespace fwtest {
namespace {

TEST(Commands, BannerNamesVersionAndQueue) {
  FakeMachine m;
  m.boot();
  EXPECT_EQ(m.next_line(), "READY PENSCRIPT 0.1.0 QUEUE:32");
  for (int a = 0; a < 3; ++a) EXPECT_EQ(m.coils(a), 0) << "coils must be off at start-up";
}

TEST(Commands, StatusBeforeHoming) {
  FakeMachine m;
  m.boot();
  m.next_line();
  EXPECT_EQ(m.command("STATUS"), "STATUS IDLE X:0 Y:0 Z:0 FREE:32 HOMED:0");
  EXPECT_EQ(m.next_line(), "OK FREE:32");
}

TEST(Commands, LimitsReportTheConfig) {
  FakeMachine m;
  m.boot();
  m.next_line();
  EXPECT_EQ(m.command("limits"), "LIMITS X:400 Y:400 Z:200 RATE:1000 ACCEL:4000 QUEUE:32");
  EXPECT_EQ(m.next_line(), "OK FREE:32");
}

TEST(Commands, DefaultConfigIsTheShippedProfile) {
  const fw::Config c = fw::default_config();
  EXPECT_EQ(c.axis[fw::kX].max_position, 54343);  // 160 mm at 339.65 steps/mm
  EXPECT_EQ(c.axis[fw::kY].max_position, 74722);
  EXPECT_EQ(c.axis[fw::kZ].max_position, 6792);
  EXPECT_EQ(c.axis[fw::kX].max_rate, 1150u);
  EXPECT_EQ(c.axis[fw::kX].accel, 3400u);
  EXPECT_EQ(c.axis[fw::kX].home_backoff, 200);
  EXPECT_EQ(c.planner, fw::PlannerMode::kLookAhead);
  EXPECT_NEAR(c.junction_deviation, 3.3965f, 1e-3f);
  EXPECT_EQ(c.junction, fw::JunctionRule::kJerk);
  for (const fw::AxisConfig& a : c.axis) EXPECT_EQ(a.jerk, 300u);
}

TEST(Commands, HomeMoveDoneWithIdsAndFreeSlots) {
  FakeMachine m;
  m.boot();
  m.next_line();
  EXPECT_EQ(m.command("HOME"), "OK ID:1 FREE:31");
  EXPECT_EQ(m.command("MOVE X:40 Y:20"), "OK ID:2 FREE:30");
  EXPECT_EQ(m.command("move z:10 f:300"), "OK ID:3 FREE:29");
  std::vector<std::string> done = m.wait_done(3);
  ASSERT_EQ(done.size(), 3u);
  EXPECT_EQ(done[0], "DONE ID:1 FREE:30");
  EXPECT_EQ(done[1], "DONE ID:2 FREE:31");
  EXPECT_EQ(done[2], "DONE ID:3 FREE:32");
  EXPECT_EQ(m.firmware().position(fw::kX), 40);
  EXPECT_EQ(m.firmware().position(fw::kY), 20);
  EXPECT_EQ(m.firmware().position(fw::kZ), 10);
  EXPECT_TRUE(m.firmware().homed());
  EXPECT_EQ(m.command("STATUS"), "STATUS IDLE X:40 Y:20 Z:10 FREE:32 HOMED:1");
  EXPECT_TRUE(m.faults().empty()) << m.faults().front();
}

TEST(Commands, StatusWhileMovingAndHoming) {
  FakeMachine m;
  m.boot();
  m.next_line();
  m.send("HOME");
  m.next_line();
  m.run_for(20000);
  EXPECT_EQ(m.firmware().state(), fw::State::kHoming);
  EXPECT_EQ(m.command("STATUS").rfind("STATUS HOMING ", 0), 0u);
  m.wait_done(1);
  m.send("MOVE X:300");
  m.next_line();
  m.run_for(50000);
  EXPECT_EQ(m.firmware().state(), fw::State::kMoving);
  EXPECT_EQ(m.command("STATUS").rfind("STATUS MOVING ", 0), 0u);
}

TEST(Commands, QueueRefusesWhenFullAndNeverDrops) {
  FakeMachine m;
  m.boot();
  m.next_line();
  m.home();
  // Pause so nothing drains, then fill every slot.
  EXPECT_EQ(m.command("PAUSE"), "OK FREE:32");
  for (int i = 0; i < 32; ++i) {
    const std::string reply = m.command("MOVE X:" + std::to_string(10 + i * 5));
    EXPECT_EQ(reply, "OK ID:" + std::to_string(2 + i) + " FREE:" + std::to_string(31 - i));
  }
  EXPECT_EQ(m.command("MOVE X:300"), "ERR 9 queue full");
  EXPECT_EQ(m.command("HOME"), "ERR 9 queue full");
  EXPECT_EQ(m.firmware().queue_free(), 0);
  EXPECT_EQ(m.command("RESUME"), "OK FREE:0");
  std::vector<std::string> done = m.wait_done(32);
  ASSERT_EQ(done.size(), 32u);
  for (int i = 0; i < 32; ++i) {
    EXPECT_EQ(done[i], "DONE ID:" + std::to_string(2 + i) + " FREE:" + std::to_string(i + 1));
  }
  EXPECT_EQ(m.firmware().position(fw::kX), 10 + 31 * 5);
}

TEST(Commands, MotorsOffIsQueuedAndUnhomes) {
  FakeMachine m;
  m.boot();
  m.next_line();
  m.home();
  EXPECT_EQ(m.command("MOVE X:50"), "OK ID:2 FREE:31");
  EXPECT_EQ(m.command("MOTORS OFF"), "OK ID:3 FREE:30");
  m.wait_done(2);
  EXPECT_EQ(m.firmware().position(fw::kX), 50) << "the move ran before the motors went off";
  EXPECT_FALSE(m.firmware().homed());
  for (int a = 0; a < 3; ++a) EXPECT_EQ(m.coils(a), 0);
  EXPECT_EQ(m.command("MOVE X:10"), "ERR 10 not homed");
  EXPECT_EQ(m.command("MOTORS ON"), "ERR 3 unknown command");
}

TEST(Commands, RepliesSurviveASlowSerialPort) {
  FakeMachine m;
  m.set_write_limit(3);  // the port takes 3 bytes per call
  m.boot();
  EXPECT_EQ(m.next_line(), "READY PENSCRIPT 0.1.0 QUEUE:32");
  m.home();
  std::string burst;
  for (int i = 0; i < 20; ++i) burst += "STATUS\nMOVE X:" + std::to_string(i + 1) + "\n";
  m.send_raw(burst);
  int statuses = 0, oks = 0, dones = 0;
  for (;;) {
    const std::string line = m.next_line(3000000);
    if (line.empty()) break;
    if (line.rfind("STATUS ", 0) == 0) ++statuses;
    if (line.rfind("OK ", 0) == 0) ++oks;
    if (line.rfind("DONE ", 0) == 0) ++dones;
  }
  EXPECT_EQ(statuses, 20);
  EXPECT_EQ(oks, 40);
  EXPECT_EQ(dones, 20);
}

}  // namespace
}  // namespace fwtest
