#include "planner.h"

#include <math.h>

#include "isqrt.h"

namespace fw {

namespace {

constexpr float kHuge = 1e30f;

bool pure_z(const Block& b) {
  return b.steps[kX] == 0 && b.steps[kY] == 0;
}

uint32_t to_u32(float v) {
  if (!(v > 0.0f)) return 0;
  if (v >= 4.0e9f) return 4000000000u;
  return static_cast<uint32_t>(v);
}

// Between a pen-up travel and a pure Z move the pen is clear of the paper: after a lift (Z toward
// its switch, which is up) and before a drop (Z away from it). Z is homed first, pen up, so the
// switch side is up on every machine this firmware drives.
bool pen_clear_junction(const Block& prev, const Block& next) {
  if (pure_z(prev)) return (prev.negative_mask & (1u << kZ)) != 0;  // a lift, then travel
  return (next.negative_mask & (1u << kZ)) == 0;                    // travel, then a drop
}

}  // namespace

Planner::Planner(const Config& config, BlockQueue& queue) : config_(config), queue_(queue) {}

void Planner::reset(const int32_t position[kAxisCount], const int8_t last_dir[kAxisCount]) {
  for (int a = 0; a < kAxisCount; ++a) {
    position_[a] = position[a];
    last_dir_[a] = last_dir[a];
  }
  have_prev_ = false;
}

void Planner::publish(Block& b) {
  b.exit_v2.store(0, std::memory_order_relaxed);
  queue_.head.store(queue_.head.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

void Planner::add_home(uint32_t id) {
  Block& b = queue_.at(queue_.head.load(std::memory_order_relaxed));
  b.kind = BlockKind::kHome;
  b.events = 0;
  b.id = id;
  publish(b);
  have_prev_ = false;
  for (int a = 0; a < kAxisCount; ++a) {
    position_[a] = 0;
    last_dir_[a] = 1;  // homing ends backing off, away from the switch
  }
}

void Planner::add_motors_off(uint32_t id) {
  Block& b = queue_.at(queue_.head.load(std::memory_order_relaxed));
  b.kind = BlockKind::kMotorsOff;
  b.events = 0;
  b.id = id;
  publish(b);
  have_prev_ = false;
  for (int a = 0; a < kAxisCount; ++a) last_dir_[a] = 0;  // gear play unknown once released
}

float Planner::junction_v2(const Block& prev, const Block& next) const {
  if (config_.planner == PlannerMode::kStopAndGo) return 0;
  if (next.takeup_mask != 0) return 0;  // the take-up runs from rest
  const bool jerk = config_.junction != JunctionRule::kDeviation;
  const bool deviation = config_.junction != JunctionRule::kJerk;
  // Where a pure Z move meets an X/Y move. Under the jerk rule a lift runs into the travel after
  // it, and the travel into the drop, at the speed the jerk allows (the pen is in the air), and so
  // do the lift and drop at the paper unless rest_at_paper: there X/Y stop (or start) and Z starts
  // (or stops) within the jerk, the same rate jump as a 90-degree corner in the writing, and the
  // pen still leaves and meets the paper exactly at the stroke's ends. Other rules stop there.
  if (pure_z(prev) != pure_z(next) &&
      !(jerk && (!config_.rest_at_paper || pen_clear_junction(prev, next)))) {
    return 0;
  }
  float limit =
      prev.nominal_path_v2 < next.nominal_path_v2 ? prev.nominal_path_v2 : next.nominal_path_v2;
  if (deviation) {
    float cos_theta = 0;  // GRBL's convention: the angle between the reversed entry and the exit
    for (int a = 0; a < kAxisCount; ++a) cos_theta -= prev.unit[a] * next.unit[a];
    if (cos_theta > 0.999999f) return 0;  // a full reversal
    if (cos_theta > -0.999999f) {
      const float sin_half = sqrtf(0.5f * (1.0f - cos_theta));
      const float accel = prev.accel_path < next.accel_path ? prev.accel_path : next.accel_path;
      const float v2 = accel * config_.junction_deviation * sin_half / (1.0f - sin_half);
      if (v2 < limit) limit = v2;
    }
  }
  if (jerk) {
    // At path speed v the axis's rate goes from v * prev.unit to v * next.unit in one step.
    for (int a = 0; a < kAxisCount; ++a) {
      const float change = fabsf(next.unit[a] - prev.unit[a]);
      if (change < 1e-6f) continue;
      const float v = static_cast<float>(config_.axis[a].jerk) / change;
      if (v * v < limit) limit = v * v;
    }
  }
  return limit;
}

void Planner::add_move(uint32_t id, const int32_t target[kAxisCount], uint32_t feed) {
  const uint32_t index = queue_.head.load(std::memory_order_relaxed);
  Block& b = queue_.at(index);
  b.kind = BlockKind::kMove;
  b.id = id;
  b.negative_mask = 0;
  b.takeup_mask = 0;
  b.events = 0;
  float length2 = 0;
  for (int a = 0; a < kAxisCount; ++a) {
    // Targets are within 0..max_position, so the difference fits in int32.
    const int32_t delta = target[a] - position_[a];
    b.steps[a] = static_cast<uint32_t>(delta < 0 ? -delta : delta);
    if (delta < 0) b.negative_mask |= static_cast<uint8_t>(1u << a);
    if (b.steps[a] > b.events) b.events = b.steps[a];
    length2 += static_cast<float>(b.steps[a]) * static_cast<float>(b.steps[a]);
    if (delta != 0) {
      const int8_t dir = delta < 0 ? -1 : 1;
      if (config_.axis[a].backlash > 0 && last_dir_[a] != 0 && last_dir_[a] != dir) {
        b.takeup_mask |= static_cast<uint8_t>(1u << a);
      }
      last_dir_[a] = dir;
    }
    position_[a] = target[a];
  }
  if (b.events == 0) {  // nothing to move: done at once, and transparent to the planning
    b.nominal_v2 = b.accel2 = b.brake_window = b.min_sum = 1;
    publish(b);
    return;
  }

  // Every axis within its own limits: the longest axis's rate and acceleration are capped so
  // that each axis, moving in proportion, stays under its max_rate and accel.
  float rate = kHuge, accel = kHuge;
  const float events = static_cast<float>(b.events);
  for (int a = 0; a < kAxisCount; ++a) {
    if (b.steps[a] == 0) continue;
    const float share = events / static_cast<float>(b.steps[a]);
    const float r = static_cast<float>(config_.axis[a].max_rate) * share;
    const float acc = static_cast<float>(config_.axis[a].accel) * share;
    if (r < rate) rate = r;
    if (acc < accel) accel = acc;
  }
  if (feed > 0 && static_cast<float>(feed) < rate) rate = static_cast<float>(feed);
  // v^2 + 2a*steps (at most 2 * nominal^2 + 2a) must fit in 32 bits.
  if (rate > 40000.0f) rate = 40000.0f;
  if (rate < 1.0f) rate = 1.0f;
  if (accel > 1.0e6f) accel = 1.0e6f;
  if (accel < 1.0f) accel = 1.0f;
  const uint32_t rate_int = static_cast<uint32_t>(rate);
  b.nominal_v2 = rate_int * rate_int;
  b.accel2 = 2u * static_cast<uint32_t>(accel);
  b.brake_window = b.nominal_v2 / b.accel2 + 1;
  b.min_sum = isqrt(b.accel2);

  const float length = sqrtf(length2);
  const float master_per_path = events / length;  // between 1/sqrt(3) and 1
  b.master_per_path2 = master_per_path * master_per_path;
  b.length = length;
  for (int a = 0; a < kAxisCount; ++a) {
    const float d = static_cast<float>(b.steps[a]) / length;
    b.unit[a] = (b.negative_mask & (1u << a)) ? -d : d;
  }
  // The same limits along the path (the planner's units): path = longest axis / master_per_path.
  b.nominal_path_v2 = static_cast<float>(b.nominal_v2) / b.master_per_path2;
  b.accel_path = 0.5f * static_cast<float>(b.accel2) / master_per_path;

  b.max_entry_v2 = 0;
  b.entry_v2 = 0;
  if (have_prev_) {
    const uint32_t tail = queue_.tail.load(std::memory_order_acquire);
    // Only while the previous block is still queued can this one be entered at speed.
    if (index - prev_index_ <= index - tail && prev_index_ != index) {
      b.max_entry_v2 = junction_v2(queue_.at(prev_index_), b);
    }
  }
  publish(b);
  have_prev_ = true;
  prev_index_ = index;
  replan();
}

void Planner::replan() {
  const uint32_t head = queue_.head.load(std::memory_order_relaxed);
  const uint32_t tail = queue_.tail.load(std::memory_order_acquire);
  const uint32_t count = head - tail;
  if (count == 0) return;

  // Reverse pass: the exit ceiling of each moving block is the entry its successor can take and
  // still brake to rest by the end of the queue.
  float exit_path_v2[kQueueCapacity] = {};
  float next_entry = 0;  // after the newest block: rest
  for (uint32_t k = count; k-- > 0;) {
    Block& b = queue_.at(tail + k);
    if (b.kind != BlockKind::kMove) {
      next_entry = 0;
      continue;
    }
    if (b.events == 0) continue;  // transparent
    exit_path_v2[k] = next_entry;
    float entry = next_entry + 2.0f * b.accel_path * b.length;
    if (entry > b.max_entry_v2) entry = b.max_entry_v2;
    next_entry = entry;
  }

  // Forward pass: what acceleration can reach, from the oldest block's planned entry (its own
  // entry was fixed when its predecessor was planned, or it starts from rest).
  bool have_prev = false;
  float prev_exit = 0;
  for (uint32_t k = 0; k < count; ++k) {
    Block& b = queue_.at(tail + k);
    if (b.kind != BlockKind::kMove) {
      have_prev = true;  // after HOME or MOTORS OFF the next move starts from rest
      prev_exit = 0;
      continue;
    }
    if (b.events == 0) continue;
    if (have_prev) b.entry_v2 = prev_exit;
    const float reach = b.entry_v2 + 2.0f * b.accel_path * b.length;
    if (exit_path_v2[k] > reach) exit_path_v2[k] = reach;
    prev_exit = exit_path_v2[k];
    have_prev = true;
  }

  // Publish newest first, only ever upward (see the header).
  for (uint32_t k = count; k-- > 0;) {
    Block& b = queue_.at(tail + k);
    if (b.kind != BlockKind::kMove || b.events == 0) continue;
    uint32_t v2 = to_u32(exit_path_v2[k] * b.master_per_path2);
    if (v2 > b.nominal_v2) v2 = b.nominal_v2;
    if (v2 > b.exit_v2.load(std::memory_order_relaxed)) {
      b.exit_v2.store(v2, std::memory_order_relaxed);
    }
  }
}

}  // namespace fw
