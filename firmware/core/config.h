// The machine's limits as the firmware sees them, all in (half-)steps. The firmware starts with
// built-in values (the RP2040 build: the default profile's); the host derives the machine's own
// from its profile (src/machine) and sets them with CONFIG (settings.h) at every connect.
#pragma once
#include <stdint.h>

#include "hal.h"

namespace fw {

// Command queue (= planner buffer) capacity. A compile-time constant because the firmware has no
// heap; it is reported in the READY banner and the LIMITS reply.
constexpr uint8_t kQueueCapacity = 32;

struct AxisConfig {
  int32_t max_position = 0;    // travel: valid targets are 0..max_position steps from the switch
  uint32_t max_rate = 1150;    // steps per second (a 28BYJ-48 at 5 V manages about 1000-1200)
  uint32_t accel = 3000;       // steps per second squared
  uint32_t home_rate = 600;    // steps per second while seeking the switch
  int32_t home_backoff = 200;  // steps moved away from the switch after it closes
  int32_t backlash = 0;        // steps taken up on every direction reversal (0 = off)
  // The largest instantaneous change of this axis's rate at a junction (steps per second), for
  // the jerk junction rule: a stepper follows a jump well under its pull-in rate without losing
  // steps (a 28BYJ-48 pulls in above 600 Hz).
  uint32_t jerk = 300;
};

enum class PlannerMode : uint8_t {
  kStopAndGo,  // the paper's firmware (AccelStepper): every move starts and ends at rest
  kLookAhead,  // GRBL-style: junction speeds from the junction-deviation rule, planned ahead
};

// How the look-ahead planner limits the speed through a junction of two moves.
enum class JunctionRule : uint8_t {
  kDeviation,  // GRBL's junction deviation (a virtual arc of deviation junction_deviation)
  kJerk,       // Marlin's classic jerk: no axis's rate jumps by more than its AxisConfig::jerk
  kBoth,       // the lower of the two
};

struct Config {
  AxisConfig axis[kAxisCount];
  PlannerMode planner = PlannerMode::kLookAhead;
  JunctionRule junction = JunctionRule::kDeviation;
  float junction_deviation = 4.0f;  // steps; GRBL's delta, 0.01 mm is ~3.4 steps at 12 mm lead
  // Under the jerk rule, where a pure Z move meets pen-down writing (the pen touches or leaves
  // the paper) the carriage still comes to rest when this is set. Off, that junction is taken at
  // the jerk like any corner: the steps follow each move exactly either way, so the ink has no
  // hook; a pen holder with a springy tip may want the stop. The other rules always stop there.
  bool rest_at_paper = false;
  uint32_t coil_idle_off_ms = 2000;  // coils off after this long at rest (0 = never switch off)
};

// The paper's machine with the shipped profile (profiles/default.json); see
// docs/machine-profile.md.
Config default_config();

// The small, fast machine that the shared protocol cases (tests/protocol/cases.json) assume, so
// the core's tests, the virtual machine and the RP2040 emulator all run them against the same
// limits. Its numbers are listed in tests/protocol/README.md.
Config protocol_test_config();

}  // namespace fw
