// The flags and figures that cross between the main loop (poll) and the step generator
// (service). Each field is written by one side only, as marked, so no locks are needed.
#pragma once
#include <stdint.h>

#include <atomic>

#include "hal.h"

namespace fw {

struct SharedState {
  // Written by the main loop.
  std::atomic<bool> hold{false};      // PAUSE: decelerate to rest and stay there
  std::atomic<uint32_t> stop_seq{0};  // bumped by STOP; the step generator answers with kStopped
  // Config::coil_idle_off_ms, which the step generator reads at rest, when CONFIG may change it
  // (every other setting it reads only while it executes a block, and CONFIG waits for rest).
  std::atomic<uint32_t> coil_idle_off_ms{0};

  // Written by the step generator.
  std::atomic<int32_t> position[kAxisCount] = {{0}, {0}, {0}};  // steps, as the coils were driven
  std::atomic<int8_t> last_dir[kAxisCount] = {{0}, {0}, {0}};   // +1/-1 of the last step, 0 unknown
  std::atomic<bool> homed{false};
  std::atomic<uint8_t> alarm{0};  // AlarmCode, 0 = none
  std::atomic<uint8_t> busy{0};   // 0 idle, else 1 + BlockKind of the block being executed
};

}  // namespace fw
