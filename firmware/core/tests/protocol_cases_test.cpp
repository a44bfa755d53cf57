// Runs the shared protocol cases (tests/protocol/cases.json, format in tests/protocol/README.md)
// against the core on the fake machine: the same cases the virtual machine and the RP2040 emulator
// run, so all three speak one protocol.
#include <gtest/gtest.h>

#include <array>
#include <nlohmann/json.hpp>

#include "fake_hal.h"
#include "tests/protocol/case_runner.h"

namespace fwtest {
namespace {

using nlohmann::json;

json load_cases() {
  return protocol_cases::load_cases(PENSCRIPT_PROTOCOL_CASES);
}

// The core on the fake machine, as the case runner sees it.
class FakeUnderTest : public protocol_cases::MachineUnderTest {
 public:
  explicit FakeUnderTest(FakeMachine& m) : m_(m) {}
  void send_raw(const std::string& bytes) override { m_.send_raw(bytes); }
  std::string next_line(uint64_t timeout_ms) override { return m_.next_line(timeout_ms * 1000); }
  void run_for_ms(uint64_t ms) override { m_.run_for(ms * 1000); }
  std::string unread() override { return m_.pending_lines() > 0 ? m_.next_line() : ""; }
  void force_switch(int axis, int state) override { m_.force_switch(axis, state); }
  bool coils_on(int axis) override { return m_.coils(axis) != 0; }
  void place(int axis, int64_t physical) override { m_.set_physical(axis, physical); }
  int64_t physical(int axis) override { return m_.physical(axis); }
  std::string fault() override {
    return m_.faults().empty() ? "" : "coil fault: " + m_.faults().front();
  }

 private:
  FakeMachine& m_;
};

// Runs one case; returns "" on success or what went wrong.
std::string run_case(const json& c, const json& defaults) {
  FakeMachine m;
  const std::array<int64_t, 3> start = protocol_cases::start_of(c, defaults);
  for (int a = 0; a < 3; ++a) m.set_physical(a, start[a]);
  m.boot();
  FakeUnderTest under_test(m);
  return protocol_cases::run_steps(c, under_test);
}

TEST(ProtocolCases, TheConfigInTheFileIsTheCoresTestConfig) {
  const json doc = load_cases();
  const json& cfg = doc.at("config");
  const fw::Config c = fw::protocol_test_config();
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const json& ax = cfg.at("axes").at(names[a]);
    EXPECT_EQ(ax.at("max_position").get<int32_t>(), c.axis[a].max_position);
    EXPECT_EQ(ax.at("max_rate").get<uint32_t>(), c.axis[a].max_rate);
    EXPECT_EQ(ax.at("accel").get<uint32_t>(), c.axis[a].accel);
    EXPECT_EQ(ax.at("home_rate").get<uint32_t>(), c.axis[a].home_rate);
    EXPECT_EQ(ax.at("home_backoff").get<int32_t>(), c.axis[a].home_backoff);
    EXPECT_EQ(ax.at("backlash").get<int32_t>(), c.axis[a].backlash);
  }
  EXPECT_EQ(cfg.at("coil_idle_off_ms").get<uint32_t>(), c.coil_idle_off_ms);
  EXPECT_FLOAT_EQ(cfg.at("junction_deviation").get<float>(), c.junction_deviation);
  EXPECT_EQ(cfg.at("planner").get<std::string>(), "lookahead");
  EXPECT_EQ(cfg.at("junction").get<std::string>(), "deviation");
  EXPECT_EQ(c.junction, fw::JunctionRule::kDeviation);
}

TEST(ProtocolCases, AllPassAgainstTheCore) {
  const json doc = load_cases();
  const json defaults = doc.value("defaults", json::object());
  ASSERT_GE(doc.at("cases").size(), 10u);
  for (const json& c : doc.at("cases")) {
    const std::string name = c.at("name").get<std::string>();
    EXPECT_EQ(run_case(c, defaults), "") << "case " << name;
  }
}

// The runner itself must be able to fail: a case with a wrong expectation is reported.
TEST(ProtocolCases, RunnerCatchesAWrongExpectation) {
  const json wrong = json::parse(R"({"name": "wrong", "steps": [
    {"expect": "^READY "}, {"send": "STATUS"}, {"expect": "^STATUS MOVING"}]})");
  EXPECT_NE(run_case(wrong, json::object()), "");
  const json short_done = json::parse(R"({"name": "no done", "steps": [
    {"expect": "^READY "}, {"send": "STATUS"}, {"wait_done": 1, "timeout_ms": 100}]})");
  EXPECT_NE(run_case(short_done, json::object()), "");
}

}  // namespace
}  // namespace fwtest
