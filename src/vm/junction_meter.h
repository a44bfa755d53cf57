// Watches the firmware's step generator from outside (after each service() call) and records every
// junction between two moves: the speed the first ended at, whether the second was entered at
// speed or from rest and why, and the largest instantaneous change of each axis's rate there. The
// firmware plans junction speeds; this checks what it actually did, so a claim such as "no axis's
// rate ever jumps by more than its jerk limit" can be read off a real job.
#pragma once
#include <stdint.h>

#include <array>

#include "firmware/core/stepper.h"

namespace vm {

// Turn angles between the directions of two moves, in step space.
enum class Turn : uint8_t { kStraight, kGentle, kCorner, kSharp, kReversal, kCount };
const char* turn_name(
    Turn t);  // straight (< 10 deg), gentle (< 45), corner (< 135), sharp, reversal

struct JunctionStats {
  uint64_t junctions = 0;  // a move entered right after another move
  uint64_t at_rest = 0;    // of them, entered from rest
  // Why those at rest were (each counted under the first that applies):
  uint64_t rest_pen = 0;     // a pen lift or drop meets the writing (pure Z against X/Y)
  uint64_t rest_pen_up = 0;  // a lift meets the travel after it, or a travel the drop after it
  uint64_t rest_takeup = 0;  // backlash take-up before the second move (compensation on)
  uint64_t rest_other = 0;   // the rest, by turn angle in rest_by_turn (stop-and-go, reversals...)
  std::array<uint64_t, static_cast<int>(Turn::kCount)> rest_by_turn{};
  // X/Y junctions (no Z-only move, no take-up) by turn angle: all, and the sum of the path speeds
  // they were taken at (steps/s), for the mean.
  std::array<uint64_t, static_cast<int>(Turn::kCount)> by_turn{};
  std::array<double, static_cast<int>(Turn::kCount)> speed_sum_by_turn{};
  // The largest instantaneous change of each axis's rate at any junction (steps/s), and where.
  std::array<double, 3> max_rate_jump{};
  uint32_t max_jump_block_id = 0;  // the command ID of the move entered at that junction
};

class JunctionMeter {
 public:
  void observe(const fw::Stepper& stepper);
  const JunctionStats& stats() const { return stats_; }
  void clear() { *this = JunctionMeter(); }
  // The firmware was replaced (a reset): keep the counts, forget the block in progress.
  void forget() {
    current_ = nullptr;
    have_prev_ = now_is_move_ = false;
  }

 private:
  struct Seen {
    uint32_t id = 0;
    float unit[3] = {0, 0, 0};
    uint8_t negative_mask = 0, takeup_mask = 0;
    bool pure_z = false;
    float master_per_path2 = 1;
    uint32_t nominal_v2 = 0;
  };
  void enter(const fw::Block& b);

  JunctionStats stats_;
  const fw::Block* current_ = nullptr;  // the block seen executing at the last call
  uint32_t current_id_ = 0;
  bool have_prev_ = false;  // prev_ is a move that ended at a known speed, with nothing between
  Seen prev_, now_;
  bool now_is_move_ = false;
  float prev_exit_path_v_ = 0;  // path speed (steps/s) at which prev_ ended
};

}  // namespace vm
