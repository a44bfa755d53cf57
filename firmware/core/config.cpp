#include "config.h"

namespace fw {

namespace {

// 4075.7728 half-steps per output revolution (the 28BYJ-48's 63.68:1 gears) on a 12 mm lead.
constexpr float kStepsPerMm = 4075.7728f / 12.0f;  // 339.65

AxisConfig shipped_axis(float travel_mm) {
  AxisConfig a;
  a.max_position = static_cast<int32_t>(travel_mm * kStepsPerMm);  // whole steps, rounded down
  a.max_rate = 1150;
  a.accel = 3400;
  a.home_rate = 600;
  a.home_backoff = 200;
  a.backlash = 0;  // off; a host turns it on with CONFIG (firmware.compensate_backlash)
  a.jerk = 300;    // half the 28BYJ-48's pull-in rate
  return a;
}

}  // namespace

Config default_config() {
  Config c;
  c.axis[kX] = shipped_axis(160.0f);
  c.axis[kY] = shipped_axis(220.0f);
  c.axis[kZ] = shipped_axis(20.0f);
  c.planner = PlannerMode::kLookAhead;
  c.junction = JunctionRule::kJerk;
  c.junction_deviation = 0.01f * kStepsPerMm;
  c.coil_idle_off_ms = 2000;
  return c;
}

Config protocol_test_config() {
  Config c;
  for (int a = 0; a < kAxisCount; ++a) {
    c.axis[a].max_position = a == kZ ? 200 : 400;
    c.axis[a].max_rate = 1000;
    c.axis[a].accel = 4000;
    c.axis[a].home_rate = 500;
    c.axis[a].home_backoff = 20;
    c.axis[a].backlash = 0;
  }
  c.planner = PlannerMode::kLookAhead;
  c.junction = JunctionRule::kDeviation;  // what the shared cases were written for
  c.junction_deviation = 4.0f;
  c.coil_idle_off_ms = 50;
  return c;
}

}  // namespace fw
