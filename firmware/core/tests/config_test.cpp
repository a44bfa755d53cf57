// CONFIG: the listing, setting all or nothing, the refusals, numbered lines, and that a setting
// changes what the motors do.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "fake_hal.h"
#include "firmware/core/crc32.h"
#include "firmware/core/settings.h"

namespace fwtest {
namespace {

using fw::kX;
using fw::kY;

struct Ready {
  Ready() {
    m.boot();
    m.next_line();
  }
  // Sends CONFIG and returns every line up to and including its OK.
  std::vector<std::string> listing(const std::string& command = "CONFIG") {
    m.send(command);
    std::vector<std::string> lines;
    for (std::string l = m.next_line(); !l.empty(); l = m.next_line()) {
      lines.push_back(l);
      if (l.rfind("OK", 0) == 0 || l.rfind("ERR", 0) == 0) break;
    }
    return lines;
  }
  std::string value(const std::string& name) {
    for (const std::string& l : listing()) {
      if (l.rfind(name + "=", 0) == 0) return l.substr(name.size() + 1);
    }
    return "(not listed)";
  }
  FakeMachine m;
};

std::string numbered(uint32_t n, const std::string& command) {
  const std::string body = "N" + std::to_string(n) + " " + command;
  char crc[9];
  std::snprintf(crc, sizeof crc, "%08X",
                static_cast<unsigned>(fw::crc32(body.data(), body.size())));
  return body + "*" + crc;
}

TEST(Config, ListsEverySettingThenOk) {
  Ready r;
  const std::vector<std::string> lines = r.listing();
  ASSERT_EQ(lines.size(), fw::setting_count() + 1);
  EXPECT_EQ(lines.front(), "X.MAX_POSITION=400");
  EXPECT_EQ(lines[1], "X.MAX_RATE=1000");
  EXPECT_EQ(lines[13], "Y.JERK=300");
  EXPECT_EQ(lines[14], "Z.MAX_POSITION=200");
  EXPECT_EQ(lines[21], "PLANNER=LOOKAHEAD");
  EXPECT_EQ(lines[22], "JUNCTION=DEVIATION");
  EXPECT_EQ(lines[23], "JUNCTION_DEVIATION=4.000");
  EXPECT_EQ(lines[24], "REST_AT_PAPER=0");
  EXPECT_EQ(lines[25], "COIL_IDLE_OFF_MS=50");
  EXPECT_EQ(lines.back(), "OK FREE:32");
  // Longer than the output room a command is sure of (Firmware::kReserve): it went out as the
  // port took it, nothing lost.
  size_t bytes = 0;
  for (const std::string& l : lines) bytes += l.size() + 1;
  EXPECT_GT(bytes, fw::Firmware::kReserve);
}

TEST(Config, ListingThroughASlowPortThenTheNextCommand) {
  Ready r;
  r.m.set_write_limit(3);
  r.m.send_raw("CONFIG\nSTATUS\n");
  std::vector<std::string> lines;
  for (std::string l = r.m.next_line(); !l.empty(); l = r.m.next_line()) lines.push_back(l);
  ASSERT_EQ(lines.size(), fw::setting_count() + 3);
  EXPECT_EQ(lines[fw::setting_count()], "OK FREE:32");
  EXPECT_EQ(lines[fw::setting_count() + 1], "STATUS IDLE X:0 Y:0 Z:0 FREE:32 HOMED:0");
}

TEST(Config, SetsSeveralAtOnceCaseInsensitively) {
  Ready r;
  EXPECT_EQ(r.m.command("config x.max_rate=500 JUNCTION=jerk junction_deviation=3.4 Y.BACKLASH=+7"),
            "OK FREE:32");
  EXPECT_EQ(r.value("X.MAX_RATE"), "500");
  EXPECT_EQ(r.value("JUNCTION"), "JERK");
  EXPECT_EQ(r.value("JUNCTION_DEVIATION"), "3.400");
  EXPECT_EQ(r.value("Y.BACKLASH"), "7");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_POSITION=300 Y.MAX_RATE=400 Z.MAX_RATE=450"), "OK FREE:32");
  EXPECT_EQ(r.m.command("LIMITS"), "LIMITS X:300 Y:400 Z:200 RATE:400 ACCEL:4000 QUEUE:32");
  EXPECT_EQ(r.m.next_line(), "OK FREE:32");
}

TEST(Config, RefusesAllOrNothingNamingTheSetting) {
  Ready r;
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=500 Y.FOO=1"), "ERR 16 unknown setting Y.FOO");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=500 y.accel=0"), "ERR 17 bad value Y.ACCEL 1..1000000");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=99999999999"), "ERR 17 bad value X.MAX_RATE 1..40000");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=5e2"), "ERR 17 bad value X.MAX_RATE 1..40000");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=1.5"), "ERR 17 bad value X.MAX_RATE 1..40000");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE="), "ERR 17 bad value X.MAX_RATE 1..40000");
  EXPECT_EQ(r.m.command("CONFIG JUNCTION_DEVIATION=1.2345"),
            "ERR 17 bad value JUNCTION_DEVIATION 0.000..100000.000");
  EXPECT_EQ(r.m.command("CONFIG JUNCTION=fast"), "ERR 17 bad value JUNCTION DEVIATION|JERK|BOTH");
  EXPECT_EQ(r.m.command("CONFIG REST_AT_PAPER=2"), "ERR 17 bad value REST_AT_PAPER 0..1");
  EXPECT_EQ(r.m.command("CONFIG X.JERK=1 X.JERK=2"), "ERR 19 repeated setting X.JERK");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE"), "ERR 8 unexpected argument");
  EXPECT_EQ(r.m.command("CONFIG =5"), "ERR 8 unexpected argument");
  EXPECT_EQ(r.value("X.MAX_RATE"), "1000") << "a refused line changes nothing";
  EXPECT_EQ(r.value("X.JERK"), "300");
}

TEST(Config, RefusedWhileMovingOrQueuedListedAnyway) {
  Ready r;
  EXPECT_EQ(r.m.command("HOME"), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=500"), "ERR 18 not at rest");
  const std::vector<std::string> during = r.listing();
  EXPECT_EQ(during.back().rfind("OK FREE:", 0), 0u) << during.back();
  r.m.wait_done(1);
  EXPECT_EQ(r.m.command("MOVE X:300"), "OK ID:2 FREE:31");
  EXPECT_EQ(r.m.command("PAUSE"), "OK FREE:31");
  r.m.run_for(200000);
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=500"), "ERR 18 not at rest") << "paused mid-move";
  EXPECT_EQ(r.m.command("STOP"), "OK FREE:32");
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=500"), "OK FREE:32");
}

TEST(Config, NumberedLinesAsAnyCommand) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "CONFIG X.MAX_RATE=500")), "OK FREE:32");
  // A resend of the same line is answered again and not run again: a change made in between by
  // hand stays.
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=600"), "OK FREE:32");
  EXPECT_EQ(r.m.command(numbered(1, "CONFIG X.MAX_RATE=500")), "OK FREE:32");
  EXPECT_EQ(r.value("X.MAX_RATE"), "600");
  // A damaged line sets nothing; a refused one does not use its number up.
  std::string damaged = numbered(2, "CONFIG X.MAX_RATE=700");
  damaged[damaged.find('7')] = '9';
  EXPECT_EQ(r.m.command(damaged), "ERR 13 bad checksum RESEND:2");
  EXPECT_EQ(r.m.command(numbered(2, "CONFIG X.FOO=1")), "ERR 16 unknown setting X.FOO");
  EXPECT_EQ(r.value("X.MAX_RATE"), "600");
  // A numbered listing, and its resend, list again.
  const std::vector<std::string> first = r.listing(numbered(2, "CONFIG"));
  ASSERT_EQ(first.size(), fw::setting_count() + 1);
  EXPECT_EQ(r.listing(numbered(2, "CONFIG")), first);
  EXPECT_EQ(r.m.command(numbered(3, "STATUS")), "STATUS IDLE X:0 Y:0 Z:0 FREE:32 HOMED:0");
}

// One step interval of a cruising axis, in microseconds.
uint32_t cruise_interval(const std::vector<StepRecord>& steps) {
  const size_t mid = steps.size() / 2;
  return steps[mid + 1].t_us - steps[mid].t_us;
}

TEST(Config, MaxRateChangesTheStepTiming) {
  Ready r;
  r.m.home();
  r.m.clear_steps();
  r.m.send("MOVE X:300");
  r.m.wait_done(1);
  EXPECT_NEAR(cruise_interval(r.m.steps(kX)), 1000.0, 2.0);  // 1000 steps/s
  r.m.next_line();
  EXPECT_EQ(r.m.command("CONFIG X.MAX_RATE=250"), "OK FREE:32");
  r.m.clear_steps();
  r.m.send("MOVE X:0");
  r.m.wait_done(1);
  EXPECT_NEAR(cruise_interval(r.m.steps(kX)), 4000.0, 2.0);  // 250 steps/s
}

TEST(Config, BacklashTakesUpOnReversal) {
  Ready r;
  r.m.home();
  EXPECT_EQ(r.m.command("CONFIG X.BACKLASH=9"), "OK FREE:32");
  r.m.send("MOVE X:100");
  r.m.wait_done(1);
  r.m.clear_steps();
  r.m.send("MOVE X:60");
  r.m.wait_done(1);
  EXPECT_EQ(r.m.steps(kX).size(), 9u + 40u) << "9 take-up steps, then the 40 of the move";
  EXPECT_EQ(r.m.firmware().position(kX), 60);
  EXPECT_TRUE(r.m.steps(kY).empty());
}

TEST(Config, CoilIdleOffAppliesAtRest) {
  Ready r;
  r.m.home();
  EXPECT_EQ(r.m.command("CONFIG COIL_IDLE_OFF_MS=0"), "OK FREE:32");
  r.m.run_for(500000);
  EXPECT_NE(r.m.coils(kX), 0) << "0: the coils stay on";
  EXPECT_EQ(r.m.command("CONFIG COIL_IDLE_OFF_MS=10"), "OK FREE:32");
  r.m.run_for(20000);
  EXPECT_EQ(r.m.coils(kX), 0) << "switched off 10 ms after the last step";
}

TEST(Config, FormatsEverySettingSoItReadsBack) {
  // Whatever a host formats with format_setting, the firmware takes and lists the same way.
  fw::Config c = fw::default_config();
  c.axis[kY].backlash = 41;
  c.junction = fw::JunctionRule::kBoth;
  c.planner = fw::PlannerMode::kStopAndGo;
  c.rest_at_paper = true;
  Ready r;
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    fw::LineText setting;
    fw::format_setting(c, i, setting);
    EXPECT_EQ(r.m.command(std::string("CONFIG ") + setting.data()), "OK FREE:32") << setting.data();
  }
  const std::vector<std::string> lines = r.listing();
  ASSERT_EQ(lines.size(), fw::setting_count() + 1);
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    fw::LineText setting;
    fw::format_setting(c, i, setting);
    EXPECT_EQ(lines[i], setting.data());
  }
}

}  // namespace
}  // namespace fwtest
