// What the step generator reports to the main loop, which turns it into protocol lines.
#pragma once
#include <stdint.h>

#include "hal.h"
#include "spsc_ring.h"

namespace fw {

struct Event {
  enum class Kind : uint8_t { kDone, kAlarm, kStopped } kind = Kind::kDone;
  uint8_t code = 0;  // AlarmCode for kAlarm
  uint8_t axis = 0;  // the axis whose switch raised the alarm
  uint32_t id = 0;   // the finished command's ID for kDone
  // kDone of a HOME that began on a homed machine: per axis, how many steps the firmware's count
  // was off where the switch closed (0: no step lost since the last homing). See Stepper.
  bool checked = false;
  int32_t drift[kAxisCount] = {0, 0, 0};
};

// At most one DONE per queued block plus an alarm and a stop are ever outstanding (the main loop
// drains events before it queues anything), so this never fills.
using EventRing = SpscRing<Event, 64>;

}  // namespace fw
