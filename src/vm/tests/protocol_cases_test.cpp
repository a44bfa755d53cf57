// The shared protocol cases (tests/protocol/cases.json, format in tests/protocol/README.md) run
// against the virtual machine: the same conversations the firmware core's fake machine and the
// RP2040 emulator pass, here through the VM's own mechanism simulation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>

#include "firmware/core/firmware.h"
#include "firmware/core/settings.h"
#include "tests/protocol/case_runner.h"
#include "vm/virtual_machine.h"
#include "vm_driver.h"

namespace {

using nlohmann::json;

const char kCases[] = PENSCRIPT_SOURCE_DIR "/tests/protocol/cases.json";

json load_cases() {
  return protocol_cases::load_cases(kCases);
}

// The cases' machine as a profile: 100 steps/mm, so that the firmware config it gives is
// fw::protocol_test_config() and a "physical step" is 0.01 mm.
constexpr double kStepsPerMm = 100;

machine::Profile cases_profile(const json& config) {
  machine::Profile p;
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const json& ax = config.at("axes").at(names[a]);
    machine::AxisProfile& ap = p.axes[a];
    ap.steps_per_rev = 1200;
    ap.lead_mm = 12;
    ap.travel_mm = ax.at("max_position").get<double>() / kStepsPerMm;
    ap.max_rate = ax.at("max_rate").get<double>();
    ap.accel = ax.at("accel").get<double>();
    ap.home_rate = ax.at("home_rate").get<double>();
    ap.home_backoff_steps = ax.at("home_backoff").get<int>();
    ap.backlash_mm = ax.at("backlash").get<double>() / kStepsPerMm;
  }
  p.pen = {1.0, 1.2, 0.5};
  p.z_compensation = {};
  p.firmware.planner = fw::PlannerMode::kLookAhead;
  p.firmware.junction =
      config.at("junction") == "deviation" ? fw::JunctionRule::kDeviation : fw::JunctionRule::kJerk;
  p.firmware.junction_deviation_mm = config.at("junction_deviation").get<double>() / kStepsPerMm;
  p.firmware.coil_idle_off_ms = config.at("coil_idle_off_ms").get<int>();
  return p;
}

// The README's physical counter p: 0 where the switch closes, home_backoff after homing.
double carriage_mm_for(const machine::Profile& p, int axis, int64_t physical) {
  return static_cast<double>(physical - p.axes[axis].home_backoff_steps) / kStepsPerMm;
}
int64_t physical_of(const vm::VirtualMachine& m, int axis) {
  const machine::Profile& p = m.options().profile;
  return std::llround(m.mechanism().position_mm(axis) * kStepsPerMm) +
         p.axes[axis].home_backoff_steps;
}

// The virtual machine, driven as a host would, as the case runner sees it.
class VmUnderTest : public protocol_cases::MachineUnderTest {
 public:
  explicit VmUnderTest(vm::VirtualMachine& m) : m_(m), host_(m) {}
  void send_raw(const std::string& bytes) override { m_.feed(bytes); }
  std::string next_line(uint64_t timeout_ms) override {
    return host_.next_line(static_cast<double>(timeout_ms) * 1e-3);
  }
  void run_for_ms(uint64_t ms) override { m_.run_until(m_.now_us() + ms * 1000); }
  std::string unread() override {
    const std::string line = host_.next_line(0);
    return m_.has_output() ? line + m_.take_output() : line;
  }
  void force_switch(int axis, int state) override { m_.force_switch(axis, state); }
  bool coils_on(int axis) override { return m_.mechanism().axis(axis).coils() != 0; }
  void place(int axis, int64_t physical) override {
    m_.place(axis, carriage_mm_for(m_.options().profile, axis, physical));
  }
  int64_t physical(int axis) override { return physical_of(m_, axis); }
  std::string fault() override {
    const vm::VmStats s = m_.stats();
    for (int a = 0; a < 3; ++a) {
      if (s.mechanism.axes[a].illegal_transitions > 0 || s.mechanism.axes[a].illegal_patterns > 0) {
        return std::string("illegal coil patterns on axis ") + "xyz"[a];
      }
    }
    return "";
  }

 private:
  vm::VirtualMachine& m_;
  vmtest::Driver host_;
};

// Runs one case; "" on success, else what went wrong.
std::string run_case(const json& c, const json& doc) {
  vm::VmOptions o;
  o.profile = cases_profile(doc.at("config"));
  o.stop_margin_mm = 1e6;  // the cases' mechanism has no hard stops
  const std::array<int64_t, 3> start =
      protocol_cases::start_of(c, doc.value("defaults", json::object()));
  for (int a = 0; a < 3; ++a) o.start_mm[a] = carriage_mm_for(o.profile, a, start[a]);
  vm::VirtualMachine m(o);
  VmUnderTest under_test(m);
  return protocol_cases::run_steps(c, under_test);
}

TEST(VmProtocolCases, TheProfileGivesTheCoresTestConfig) {
  const fw::Config want = fw::protocol_test_config();
  const fw::Config got = cases_profile(load_cases().at("config")).firmware_config();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(got.axis[a].max_position, want.axis[a].max_position) << a;
    EXPECT_EQ(got.axis[a].max_rate, want.axis[a].max_rate) << a;
    EXPECT_EQ(got.axis[a].accel, want.axis[a].accel) << a;
    EXPECT_EQ(got.axis[a].home_rate, want.axis[a].home_rate) << a;
    EXPECT_EQ(got.axis[a].home_backoff, want.axis[a].home_backoff) << a;
    EXPECT_EQ(got.axis[a].backlash, want.axis[a].backlash) << a;
  }
  EXPECT_FLOAT_EQ(got.junction_deviation, want.junction_deviation);
  EXPECT_EQ(got.coil_idle_off_ms, want.coil_idle_off_ms);
  EXPECT_EQ(got.planner, want.planner);
  // Every setting, as CONFIG lists them (the cases list them too), so none can differ unseen.
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    fw::LineText w, g;
    fw::format_setting(want, i, w);
    fw::format_setting(got, i, g);
    EXPECT_STREQ(g.data(), w.data());
  }
}

TEST(VmProtocolCases, AllPassAgainstTheVirtualMachine) {
  const json doc = load_cases();
  ASSERT_GE(doc.at("cases").size(), 10u);
  for (const json& c : doc.at("cases")) {
    EXPECT_EQ(run_case(c, doc), "") << "case " << c.at("name").get<std::string>();
  }
}

TEST(VmProtocolCases, RunnerCatchesAWrongExpectation) {
  const json doc = load_cases();
  const json wrong = json::parse(R"({"name": "wrong", "steps": [
    {"expect": "^READY "}, {"send": "STATUS"}, {"expect": "^STATUS MOVING"}]})");
  EXPECT_NE(run_case(wrong, doc), "");
  const json moved = json::parse(R"({"name": "moved", "steps": [
    {"expect": "^READY "}, {"physical": {"x": 31}}]})");
  EXPECT_NE(run_case(moved, doc), "");
}

}  // namespace
