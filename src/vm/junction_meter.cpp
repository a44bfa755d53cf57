#include "junction_meter.h"

#include <algorithm>
#include <cmath>

namespace vm {

namespace {

Turn turn_of(const float a[3], const float b[3]) {
  double dot = 0;
  for (int i = 0; i < 3; ++i) dot += static_cast<double>(a[i]) * b[i];
  const double deg = std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
  if (deg < 10) return Turn::kStraight;
  if (deg < 45) return Turn::kGentle;
  if (deg < 135) return Turn::kCorner;
  if (deg < 179.9) return Turn::kSharp;
  return Turn::kReversal;
}

}  // namespace

const char* turn_name(Turn t) {
  switch (t) {
    case Turn::kStraight:
      return "straight";
    case Turn::kGentle:
      return "gentle";
    case Turn::kCorner:
      return "corner";
    case Turn::kSharp:
      return "sharp";
    case Turn::kReversal:
      return "reversal";
    default:
      return "?";
  }
}

void JunctionMeter::observe(const fw::Stepper& stepper) {
  const fw::Block* b = stepper.block();
  if (b == current_ && (b == nullptr || b->id == current_id_)) return;
  if (current_ != nullptr) {
    // The block seen last has ended. A block always ends with the step generator idle until its
    // next service() call, so the speed it ended at is still there to read.
    have_prev_ = now_is_move_ && b == nullptr;
    prev_ = now_;
    prev_exit_path_v_ =
        have_prev_ ? std::sqrt(static_cast<float>(stepper.speed_v2()) / now_.master_per_path2) : 0;
    current_ = nullptr;
  }
  if (b == nullptr) return;
  current_ = b;
  current_id_ = b->id;
  enter(*b);
}

void JunctionMeter::enter(const fw::Block& b) {
  now_is_move_ = b.kind == fw::BlockKind::kMove;
  if (!now_is_move_) {
    have_prev_ = false;  // HOME: what follows starts from rest, and is no junction
    return;
  }
  now_.id = b.id;
  for (int a = 0; a < 3; ++a) now_.unit[a] = b.unit[a];
  now_.negative_mask = b.negative_mask;
  now_.takeup_mask = b.takeup_mask;
  now_.pure_z = b.steps[fw::kX] == 0 && b.steps[fw::kY] == 0;
  now_.master_per_path2 = b.master_per_path2;
  now_.nominal_v2 = b.nominal_v2;
  if (!have_prev_) return;

  // The step generator carries the path speed into the next block, capped at its nominal speed,
  // unless a take-up has to run from rest first.
  const double exit_v = prev_exit_path_v_;
  double entry_v = now_.takeup_mask != 0 ? 0.0 : exit_v;
  entry_v = std::min(entry_v, std::sqrt(now_.nominal_v2 / static_cast<double>(b.master_per_path2)));
  ++stats_.junctions;
  for (int a = 0; a < 3; ++a) {
    const double jump = std::fabs(entry_v * now_.unit[a] - exit_v * prev_.unit[a]);
    if (jump > stats_.max_rate_jump[a]) {
      stats_.max_rate_jump[a] = jump;
      stats_.max_jump_block_id = b.id;
    }
  }
  const Turn turn = turn_of(prev_.unit, now_.unit);
  const int t = static_cast<int>(turn);
  const bool z_meets_xy = prev_.pure_z != now_.pure_z;
  if (!z_meets_xy && now_.takeup_mask == 0) {
    ++stats_.by_turn[t];
    stats_.speed_sum_by_turn[t] += entry_v;
  }
  if (entry_v > 0) return;
  ++stats_.at_rest;
  if (now_.takeup_mask != 0) {
    ++stats_.rest_takeup;
  } else if (z_meets_xy) {
    // As the firmware tells them apart: Z toward its switch is up.
    const bool pen_up = prev_.pure_z ? (prev_.negative_mask & (1u << fw::kZ)) != 0
                                     : (now_.negative_mask & (1u << fw::kZ)) == 0;
    ++(pen_up ? stats_.rest_pen_up : stats_.rest_pen);
  } else {
    ++stats_.rest_other;
    ++stats_.rest_by_turn[t];
  }
}

}  // namespace vm
