// The step generator: the consumer side of the command queue. service() runs the block at the
// queue's tail one step event at a time: Bresenham's integer distribution over the axes, a speed
// that follows the planner's ceilings with constant acceleration, homing, backlash take-up, feed
// hold, STOP, limit-switch alarms and the coils' idle switch-off.
//
// The speed law, evaluated once per step of the longest axis with integers only:
//   v^2[next] = min(v^2 + 2a, nominal^2, exit^2 + 2a * steps_left)
// (exit being the ceiling the planner wrote for the block's end), and the time to the next step is
// 2 / (v + v[next]), which is exact for constant acceleration. Because the ceilings are read every
// step, the planner may raise them at any time, even for the block being executed.
#pragma once
#include <stdint.h>

#include "block.h"
#include "config.h"
#include "events.h"
#include "hal.h"
#include "protocol.h"
#include "shared_state.h"

namespace fw {

class Stepper {
 public:
  // Longest that service() asks to wait, so limit switches are sampled at least every 1 ms.
  static constexpr uint32_t kMaxWaitUs = 1000;
  // Settle time after re-energising coils that were switched off, before the first step.
  static constexpr uint32_t kSettleUs = 5000;

  Stepper(Hal& hal, const Config& config, BlockQueue& queue, EventRing& events,
          SharedState& shared);

  void begin();
  uint32_t service();

  // Read-only views for instruments outside the step path (the virtual machine's junction meter):
  // the block being executed (nullptr between blocks) and the longest axis's speed^2, which right
  // after a block has finished is the speed it ended at.
  const Block* block() const { return block_; }
  uint32_t speed_v2() const { return v2_; }
  // The MOVE and HOME commands finished since begin() (a move dropped after an alarm is not):
  // the virtual machine places faults by it (vm/faults.h, reset-after-move).
  uint32_t motions_done() const { return motions_done_; }

 private:
  enum class Stage : uint8_t {
    kNone,
    kTakeup,      // kMove: backlash take-up before the real steps
    kRun,         // kMove: the real steps
    kPreBackoff,  // kHome: the switch was closed at the start; move off it first
    kSeek,        // kHome: toward the switch until it closes
    kBackoff,     // kHome: away from the switch
    kVerify,      // kHome: the switch must have opened again
  };

  void take_requests();
  void start_next_block();
  void finish_block();
  void flush_queue();
  void raise_alarm(AlarmCode code, int axis);
  bool ensure_energized();  // false: coils were off, now on; the first step waits kSettleUs
  void step(int axis, bool negative, bool counted);
  void schedule(uint32_t interval);
  void move_event();
  void home_event();
  void begin_home_axis();
  void begin_seek(int axis);
  bool report(const Event& e) { return events_.push(e); }

  Hal& hal_;
  const Config& config_;
  BlockQueue& queue_;
  EventRing& events_;
  SharedState& shared_;

  Block* block_ = nullptr;  // the block being executed, nullptr when none
  Stage stage_ = Stage::kNone;
  bool held_ = false;          // feed hold (or a STOP) has brought the block to rest
  uint32_t now_ = 0;           // micros() at the start of this service() call
  uint32_t next_due_ = 0;      // when the next step event is due (micros)
  uint32_t last_step_us_ = 0;  // for the idle switch-off
  bool energized_ = false;
  uint32_t motions_done_ = 0;
  uint8_t phase_[kAxisCount] = {0, 0, 0};  // index into kHalfStepPattern, kept while coils are off

  // Moves.
  uint32_t event_ = 0;                     // step events done in this block
  int32_t error_[kAxisCount] = {0, 0, 0};  // Bresenham accumulators
  int32_t takeup_left_[kAxisCount] = {0, 0, 0};
  uint32_t takeup_interval_ = 0;
  uint32_t v2_ = 0;                // current speed^2 of the block's longest axis
  uint32_t v_ = 0;                 // its square root
  float master_per_path2_ = 1.0f;  // of the last move block, to carry speed into the next

  // Homing.
  uint8_t home_order_ = 0;  // index into kHomeOrder
  int32_t home_count_ = 0;
  uint32_t home_interval_ = 0;
  // The skipped-step check: a HOME on a homed machine finds each switch where the count says it
  // is, unless steps were lost since. home_drift_ is the count at the switch less that place.
  bool home_checks_ = false;  // this HOME began homed: its drift means something
  int8_t seek_dir_ = 0;       // the axis's last direction when its seek began
  int32_t home_drift_[kAxisCount] = {0, 0, 0};

  bool stopping_ = false;
  uint32_t stop_seen_ = 0;
};

}  // namespace fw
