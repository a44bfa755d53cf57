#include "machine/profile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Profile, DefaultIsThePapersMachine) {
  machine::Profile p = machine::default_profile();
  EXPECT_NEAR(p.axes[0].steps_per_mm(), 4075.7728 / 12.0, 1e-9);
  // About 200 mm/min at no more than ~1150 half-steps/s, as the paper reports.
  double mm_per_min = p.axes[0].max_rate / p.axes[0].steps_per_mm() * 60;
  EXPECT_GT(mm_per_min, 180);
  EXPECT_LT(mm_per_min, 220);
  EXPECT_LE(p.axes[0].max_rate, 1200);
}

TEST(Profile, JsonRoundTrip) {
  machine::Profile p = machine::default_profile();
  machine::Profile q = machine::parse_profile(machine::profile_to_json(p));
  EXPECT_EQ(q.name, p.name);
  EXPECT_DOUBLE_EQ(q.axes[1].travel_mm, p.axes[1].travel_mm);
  EXPECT_DOUBLE_EQ(q.z_compensation.ky, p.z_compensation.ky);
  EXPECT_EQ(q.firmware.planner, p.firmware.planner);
  EXPECT_EQ(q.firmware.junction, p.firmware.junction);
  EXPECT_DOUBLE_EQ(q.axes[2].jerk, p.axes[2].jerk);
  EXPECT_EQ(q.firmware.rest_at_paper, p.firmware.rest_at_paper);
  EXPECT_DOUBLE_EQ(q.pen.lift_clearance_mm, p.pen.lift_clearance_mm);
}

TEST(Profile, RestAtPaperAndLiftClearanceAreReadAndChecked) {
  machine::Profile p = machine::default_profile();
  EXPECT_FALSE(p.firmware_config().rest_at_paper);
  EXPECT_DOUBLE_EQ(p.pen.lift_clearance_mm, 0.5);
  machine::Profile q = machine::parse_profile(
      R"({"pen":{"lift_clearance_mm":0},"firmware":{"rest_at_paper":true}})");
  EXPECT_TRUE(q.firmware_config().rest_at_paper);
  EXPECT_DOUBLE_EQ(q.pen.lift_clearance_mm, 0.0);
  EXPECT_THROW(machine::parse_profile(R"({"firmware":{"rest_at_paper":"yes"}})"),
               machine::ProfileError);
  EXPECT_THROW(machine::parse_profile(R"({"pen":{"lift_clearance_mm":-1}})"),
               machine::ProfileError);
}

TEST(Profile, JerkJunctionRuleReachesTheFirmware) {
  machine::Profile p = machine::default_profile();
  EXPECT_EQ(p.firmware.junction, fw::JunctionRule::kJerk);
  EXPECT_EQ(p.firmware_config().junction, fw::JunctionRule::kJerk);
  EXPECT_EQ(p.firmware_config().axis[1].jerk, 300u);
  machine::Profile q =
      machine::parse_profile(R"({"axes":{"x":{"jerk":250}},"firmware":{"junction":"both"}})");
  EXPECT_EQ(q.firmware_config().junction, fw::JunctionRule::kBoth);
  EXPECT_EQ(q.firmware_config().axis[0].jerk, 250u);
  EXPECT_EQ(machine::parse_profile(R"({"firmware":{"junction":"deviation"}})").firmware.junction,
            fw::JunctionRule::kDeviation);
  EXPECT_THROW(machine::parse_profile(R"({"firmware":{"junction":"fast"}})"),
               machine::ProfileError);
  EXPECT_THROW(machine::parse_profile(R"({"axes":{"z":{"jerk":-1}}})"), machine::ProfileError);
}

TEST(Profile, FirmwareConfigInSteps) {
  machine::Profile p = machine::default_profile();
  fw::Config c = p.firmware_config();
  EXPECT_EQ(c.axis[0].max_position, static_cast<int32_t>(std::floor(160 * 4075.7728 / 12.0)));
  EXPECT_EQ(c.axis[2].max_rate, 1150u);
}

TEST(Profile, BacklashCompensationOnlyWhenAsked) {
  machine::Profile p = machine::default_profile();
  EXPECT_FALSE(p.firmware.compensate_backlash);
  for (const fw::AxisConfig& a : p.firmware_config().axis) EXPECT_EQ(a.backlash, 0);
  p = machine::parse_profile(R"({"axes":{"y":{"backlash_mm":0.1}},
                                 "firmware":{"compensate_backlash":true}})");
  EXPECT_EQ(p.firmware_config().axis[1].backlash, 34);  // 0.1 mm at 339.65 steps/mm
  EXPECT_EQ(p.firmware_config().axis[0].backlash, 0);   // no backlash_mm given
  EXPECT_TRUE(machine::parse_profile(machine::profile_to_json(p)).firmware.compensate_backlash);
  EXPECT_THROW(machine::parse_profile(R"({"firmware":{"compensate_backlash":1}})"),
               machine::ProfileError);
}

TEST(Profile, RejectsBadValuesNamingTheKey) {
  try {
    machine::parse_profile(R"({"axes":{"y":{"lead_mm":-3}}})");
    FAIL() << "negative lead accepted";
  } catch (const machine::ProfileError& e) {
    EXPECT_NE(std::string(e.what()).find("axes.y.lead_mm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(machine::parse_profile("not json"), machine::ProfileError);
  EXPECT_THROW(machine::parse_profile(R"({"firmware":{"planner":"fast"}})"), machine::ProfileError);
  EXPECT_THROW(machine::parse_profile(R"({"pen":{"up_z_mm":12,"contact_z_mm":10}})"),
               machine::ProfileError);
}

TEST(Profile, ZCompensationIsAReluOfDistance) {
  machine::ZCompensation z{0, 0, 0.01, 40, 0.02, 60};
  EXPECT_DOUBLE_EQ(z.offset_at(30, 50), 0);
  EXPECT_NEAR(z.offset_at(50, 50), 0.1, 1e-12);
  EXPECT_NEAR(z.offset_at(50, 70), 0.1 + 0.2, 1e-12);
}

}  // namespace
