// The case runner on a scripted machine: it must pass what the README allows and fail the rest.
#include "tests/protocol/case_runner.h"

#include <gtest/gtest.h>

#include <deque>

namespace {

using nlohmann::json;

// Replies are queued by the test; what was sent and how long it ran are recorded.
class Scripted : public protocol_cases::MachineUnderTest {
 public:
  std::deque<std::string> lines;
  std::string sent, late;  // `late`: output that appears while time runs
  uint64_t ran_ms = 0;
  int64_t p[3] = {30, 30, 30};
  int forced[3] = {-1, -1, -1};
  bool coils = false;
  std::string mechanism_fault;

  void send_raw(const std::string& bytes) override { sent += bytes; }
  std::string next_line(uint64_t) override {
    if (lines.empty()) return "";
    std::string l = lines.front();
    lines.pop_front();
    return l;
  }
  void run_for_ms(uint64_t ms) override {
    ran_ms += ms;
    if (!late.empty()) lines.push_back(late);
    late.clear();
  }
  std::string unread() override { return lines.empty() ? "" : next_line(0); }
  void force_switch(int axis, int state) override { forced[axis] = state; }
  bool coils_on(int) override { return coils; }
  void place(int axis, int64_t physical) override { p[axis] = physical; }
  int64_t physical(int axis) override { return p[axis]; }
  std::string fault() override { return mechanism_fault; }
};

json steps(const char* text) {
  return json{{"steps", json::parse(text)}};
}

TEST(CaseRunner, ExpectSkipsDonesAndWaitDoneCountsThem) {
  Scripted m;
  m.lines = {"READY penscript", "DONE 1", "OK 2", "DONE 2"};
  EXPECT_EQ(protocol_cases::run_steps(
                steps(R"([{"send": "MOVE X:1"}, {"expect": "^READY "}, {"expect": "^OK \\d"},
                          {"wait_done": 2}])"),
                m),
            "");
  EXPECT_EQ(m.sent, "MOVE X:1\n");
}

TEST(CaseRunner, FailsOnAnotherLineAMissingLineOrTooFewDones) {
  Scripted m;
  m.lines = {"ERR 3 bad"};
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"expect": "^OK"}])"), m).find("got \"ERR 3"),
            std::string::npos);
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"expect": "^OK"}])"), m).find("no line came"),
            std::string::npos);
  m.lines = {"DONE 1", "STATUS IDLE"};
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"wait_done": 2}])"), m).find("before the DONEs"),
            std::string::npos);
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"wait_done": 1}])"), m).find("only 0 DONE"),
            std::string::npos);
}

TEST(CaseRunner, QuietMeansNothingArrives) {
  Scripted m;
  EXPECT_EQ(protocol_cases::run_steps(steps(R"([{"quiet_ms": 50}, {"wait_ms": 20}])"), m), "");
  EXPECT_EQ(m.ran_ms, 70u);
  m.late = "DONE 9";
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"quiet_ms": 50}])"), m).find("got \"DONE 9\""),
            std::string::npos);
}

TEST(CaseRunner, MechanismStepsAndTheFinalFault) {
  Scripted m;
  EXPECT_EQ(
      protocol_cases::run_steps(steps(R"([{"place": {"z": 7}}, {"physical": {"z": 7, "x": 30}},
                          {"switch": {"axis": "y", "closed": true}},
                          {"switch": {"axis": "x", "closed": null}},
                          {"coils": {"axis": "x", "on": false}}])"),
                                m),
      "");
  EXPECT_EQ(m.forced[1], 1);
  EXPECT_EQ(m.forced[0], -1);
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"physical": {"x": 31}}])"), m).find("x is at 30"),
            std::string::npos);
  m.coils = true;
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"coils": {"axis": "z", "on": false}}])"), m)
                .find("coils are on"),
            std::string::npos);
  EXPECT_NE(protocol_cases::run_steps(steps(R"([{"dance": 1}])"), m).find("unknown step"),
            std::string::npos);
  m.mechanism_fault = "illegal coil patterns on axis x";
  EXPECT_EQ(protocol_cases::run_steps(steps("[]"), m), "illegal coil patterns on axis x");
}

TEST(CaseRunner, RawBytesAndStartPositions) {
  EXPECT_EQ(protocol_cases::bytes_of("A\u00ff\u0007"), std::string("A\xff\x07"));
  EXPECT_THROW(protocol_cases::bytes_of("\u0100"), std::runtime_error);
  Scripted m;
  protocol_cases::run_steps(steps(R"([{"send_raw": "M\u00ffV"}])"), m);
  EXPECT_EQ(m.sent, std::string("M\xffV"));
  const json defaults = {{"start", {{"x", 5}, {"y", 6}}}};
  const std::array<int64_t, 3> s = protocol_cases::start_of({{"start", {{"y", -2}}}}, defaults);
  EXPECT_EQ(s[0], 5);
  EXPECT_EQ(s[1], -2);
  EXPECT_EQ(s[2], 30);
  EXPECT_THROW(protocol_cases::start_of({{"start", {{"w", 1}}}}, json::object()),
               std::runtime_error);
}

}  // namespace
