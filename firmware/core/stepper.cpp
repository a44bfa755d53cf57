#include "stepper.h"

#include "coils.h"
#include "isqrt.h"
#include "protocol.h"

namespace fw {

namespace {

constexpr int kHomeOrder[kAxisCount] = {kZ, kX, kY};  // pen up first, then the page axes

uint32_t interval_for_rate(uint32_t rate) {
  if (rate == 0) rate = 1;
  return (1000000u + rate - 1) / rate;  // rounded up: never faster than asked
}

bool due(uint32_t now, uint32_t when) {
  return static_cast<int32_t>(now - when) >= 0;
}

// How far homing seeks before it gives up: the whole travel, both back-offs and a margin.
int32_t seek_limit(const AxisConfig& a) {
  return a.max_position + 2 * a.home_backoff + a.max_position / 16 + 16;
}

}  // namespace

Stepper::Stepper(Hal& hal, const Config& config, BlockQueue& queue, EventRing& events,
                 SharedState& shared)
    : hal_(hal), config_(config), queue_(queue), events_(events), shared_(shared) {}

void Stepper::begin() {
  for (int a = 0; a < kAxisCount; ++a) hal_.set_coils(a, 0);
  energized_ = false;
  now_ = hal_.micros();
  next_due_ = last_step_us_ = now_;
}

uint32_t Stepper::service() {
  now_ = hal_.micros();
  take_requests();

  // A switch that closes during a move means the machine is not where it believes: stop at once.
  // (Homing watches its own switch; the others may legitimately be closed before their turn.)
  if (block_ != nullptr && block_->kind == BlockKind::kMove) {
    for (int a = 0; a < kAxisCount; ++a) {
      if (hal_.limit_closed(a)) {
        raise_alarm(AlarmCode::kLimitSwitch, a);
        return kMaxWaitUs;
      }
    }
  }

  if (block_ == nullptr) start_next_block();
  if (block_ != nullptr && due(now_, next_due_) && ensure_energized()) {
    if (block_->kind == BlockKind::kMove) {
      move_event();
    } else {
      home_event();
    }
  }

  const bool at_rest = block_ == nullptr || held_;
  const uint32_t idle_off_ms = shared_.coil_idle_off_ms.load(std::memory_order_relaxed);
  if (at_rest && energized_ && idle_off_ms > 0 && (now_ - last_step_us_) / 1000u >= idle_off_ms) {
    // The phase index stays in phase_, so the same pattern is re-energised before moving again.
    for (int a = 0; a < kAxisCount; ++a) hal_.set_coils(a, 0);
    energized_ = false;
  }

  if (held_ || queue_.used() == 0) return kMaxWaitUs;
  if (due(now_, next_due_)) return 0;
  const uint32_t wait = next_due_ - now_;
  return wait < kMaxWaitUs ? wait : kMaxWaitUs;
}

void Stepper::take_requests() {
  const uint32_t seq = shared_.stop_seq.load(std::memory_order_acquire);
  if (seq != stop_seen_) {
    stop_seen_ = seq;
    stopping_ = true;
  }
  if (!stopping_) return;
  // Moves decelerate first (move_event brakes while stopping_); homing and take-up run slowly
  // enough to stop on the spot.
  const bool at_rest =
      block_ == nullptr || block_->kind != BlockKind::kMove || stage_ == Stage::kTakeup || v2_ == 0;
  if (!at_rest) return;
  flush_queue();
  stopping_ = false;
  Event e;
  e.kind = Event::Kind::kStopped;
  report(e);
}

void Stepper::flush_queue() {
  queue_.tail.store(queue_.head.load(std::memory_order_acquire), std::memory_order_release);
  block_ = nullptr;
  stage_ = Stage::kNone;
  held_ = false;
  v2_ = v_ = 0;
  shared_.busy.store(0, std::memory_order_release);
}

void Stepper::raise_alarm(AlarmCode code, int axis) {
  shared_.alarm.store(static_cast<uint8_t>(code), std::memory_order_release);
  shared_.homed.store(false, std::memory_order_release);
  flush_queue();
  Event e;
  e.kind = Event::Kind::kAlarm;
  e.code = static_cast<uint8_t>(code);
  e.axis = static_cast<uint8_t>(axis);
  report(e);
  if (stopping_) {  // a STOP in progress is answered too: everything has stopped
    stopping_ = false;
    Event s;
    s.kind = Event::Kind::kStopped;
    report(s);
  }
}

void Stepper::start_next_block() {
  for (;;) {
    const uint32_t tail = queue_.tail.load(std::memory_order_relaxed);
    if (queue_.head.load(std::memory_order_acquire) == tail) {
      v2_ = v_ = 0;  // nothing follows: the planner ended the last block at rest
      shared_.busy.store(0, std::memory_order_release);
      return;
    }
    Block& b = queue_.at(tail);
    const bool alarm = shared_.alarm.load(std::memory_order_relaxed) != 0;
    if (b.kind == BlockKind::kMove && (alarm || b.events == 0)) {
      // A zero-length move is done at once (its speed carries over); after an alarm a move that
      // slipped in before the main loop saw it is dropped without a DONE.
      if (!alarm) {
        Event e;
        e.kind = Event::Kind::kDone;
        e.id = b.id;
        if (!report(e)) return;
        ++motions_done_;
      }
      queue_.tail.store(tail + 1, std::memory_order_release);
      continue;
    }
    if (b.kind == BlockKind::kMotorsOff) {
      for (int a = 0; a < kAxisCount; ++a) {
        hal_.set_coils(a, 0);
        shared_.last_dir[a].store(0, std::memory_order_relaxed);
      }
      energized_ = false;
      shared_.homed.store(false, std::memory_order_release);
      v2_ = v_ = 0;
      Event e;
      e.kind = Event::Kind::kDone;
      e.id = b.id;
      if (!report(e)) return;
      queue_.tail.store(tail + 1, std::memory_order_release);
      continue;
    }

    block_ = &b;
    held_ = false;
    shared_.busy.store(static_cast<uint8_t>(1 + static_cast<uint8_t>(b.kind)),
                       std::memory_order_release);
    if (b.kind == BlockKind::kHome) {
      v2_ = v_ = 0;
      home_checks_ = shared_.homed.load(std::memory_order_relaxed);
      for (int32_t& d : home_drift_) d = 0;
      shared_.homed.store(false, std::memory_order_release);
      home_order_ = 0;
      begin_home_axis();
    } else {
      event_ = 0;
      for (int a = 0; a < kAxisCount; ++a) {
        error_[a] = 0;
        takeup_left_[a] = (b.takeup_mask & (1u << a)) ? config_.axis[a].backlash : 0;
      }
      if (b.takeup_mask != 0) {
        uint32_t rate = 0xFFFFFFFFu;
        for (int a = 0; a < kAxisCount; ++a) {
          if ((b.takeup_mask & (1u << a)) && config_.axis[a].home_rate < rate) {
            rate = config_.axis[a].home_rate;
          }
        }
        takeup_interval_ = interval_for_rate(rate);
        stage_ = Stage::kTakeup;
        v2_ = v_ = 0;
      } else {
        stage_ = Stage::kRun;
      }
      if (v2_ > 0) {  // carried over a junction: same path speed, this block's longest axis
        const float scaled = static_cast<float>(v2_) * (b.master_per_path2 / master_per_path2_);
        v2_ = scaled < static_cast<float>(b.nominal_v2) ? static_cast<uint32_t>(scaled)
                                                        : b.nominal_v2;
        v_ = isqrt(v2_);
      }
      master_per_path2_ = b.master_per_path2;
    }
    if (v2_ == 0 && due(now_, next_due_)) next_due_ = now_;  // from rest: start now
    return;
  }
}

void Stepper::finish_block() {
  Event e;
  e.kind = Event::Kind::kDone;
  e.id = block_->id;
  if (block_->kind == BlockKind::kHome && home_checks_) {
    e.checked = true;
    for (int a = 0; a < kAxisCount; ++a) e.drift[a] = home_drift_[a];
  }
  report(e);
  ++motions_done_;
  queue_.tail.store(queue_.tail.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  block_ = nullptr;
  stage_ = Stage::kNone;
  held_ = false;
  shared_.busy.store(0, std::memory_order_release);
}

bool Stepper::ensure_energized() {
  if (energized_) return true;
  for (int a = 0; a < kAxisCount; ++a) hal_.set_coils(a, kHalfStepPattern[phase_[a]]);
  energized_ = true;
  last_step_us_ = now_;
  next_due_ = now_ + kSettleUs;
  return false;
}

void Stepper::step(int axis, bool negative, bool counted) {
  phase_[axis] = next_phase(phase_[axis], negative);
  hal_.set_coils(axis, kHalfStepPattern[phase_[axis]]);
  if (counted) {
    const int32_t p = shared_.position[axis].load(std::memory_order_relaxed);
    shared_.position[axis].store(negative ? p - 1 : p + 1, std::memory_order_relaxed);
  }
  shared_.last_dir[axis].store(negative ? -1 : 1, std::memory_order_relaxed);
  last_step_us_ = now_;
}

void Stepper::schedule(uint32_t interval) {
  next_due_ += interval;
  // Called late (a long interrupt elsewhere)? Drop the debt rather than catch up with a burst.
  if (static_cast<int32_t>(now_ - next_due_) > 0) next_due_ = now_;
}

void Stepper::move_event() {
  Block& b = *block_;
  const bool braking = stopping_ || shared_.hold.load(std::memory_order_relaxed);
  if (stage_ == Stage::kTakeup) {
    if (braking) {
      held_ = true;
      next_due_ = now_;
      return;
    }
    held_ = false;
    bool more = false;
    for (int a = 0; a < kAxisCount; ++a) {
      if (takeup_left_[a] > 0) {
        step(a, (b.negative_mask & (1u << a)) != 0, false);  // play, not travel: not counted
        more |= --takeup_left_[a] > 0;
      }
    }
    if (!more) stage_ = Stage::kRun;  // the real steps start from rest
    schedule(takeup_interval_);
    return;
  }

  if (braking && v2_ == 0) {  // feed hold reached rest: wait here, mid-block
    held_ = true;
    next_due_ = now_;
    return;
  }
  held_ = false;

  // Bresenham: each axis steps when its share of the longest axis's count crosses a half step,
  // so after k events it has made round(k * steps / events) steps, exactly `steps` at the end.
  for (int a = 0; a < kAxisCount; ++a) {
    if (b.steps[a] == 0) continue;
    error_[a] += static_cast<int32_t>(b.steps[a]);
    if (2 * error_[a] >= static_cast<int32_t>(b.events)) {
      error_[a] -= static_cast<int32_t>(b.events);
      step(a, (b.negative_mask & (1u << a)) != 0, true);
    }
  }
  ++event_;

  // The speed at the next step: accelerate, but stay under the nominal speed and under the
  // braking curve that ends at the exit ceiling.
  const uint32_t left = b.events - event_;
  uint32_t target = v2_ + b.accel2;
  if (target > b.nominal_v2) target = b.nominal_v2;
  if (left <= b.brake_window) {
    const uint32_t brake = b.exit_v2.load(std::memory_order_relaxed) + b.accel2 * left;
    if (target > brake) target = brake;
  }
  if (braking) {
    const uint32_t down = v2_ > b.accel2 ? v2_ - b.accel2 : 0;
    if (target > down) target = down;
  }
  const uint32_t v_next = isqrt(target);
  uint32_t sum = v_ + v_next;
  if (sum < b.min_sum) sum = b.min_sum;  // the first step from rest takes sqrt(2 / a)
  v2_ = target;
  v_ = v_next;
  schedule((2000000u + sum - 1) / sum);
  if (event_ >= b.events) finish_block();
}

void Stepper::begin_home_axis() {
  const int a = kHomeOrder[home_order_];
  home_interval_ = interval_for_rate(config_.axis[a].home_rate);
  if (hal_.limit_closed(a)) {
    stage_ = Stage::kPreBackoff;
    home_count_ = config_.axis[a].home_backoff > 0 ? config_.axis[a].home_backoff : 1;
  } else {
    begin_seek(a);
  }
}

void Stepper::begin_seek(int axis) {
  stage_ = Stage::kSeek;
  home_count_ = 0;
  seek_dir_ = shared_.last_dir[axis].load(std::memory_order_relaxed);
}

void Stepper::home_event() {
  if (stopping_ || shared_.hold.load(std::memory_order_relaxed)) {
    held_ = true;  // homing runs at a constant, slow rate: it can stop on the spot
    next_due_ = now_;
    return;
  }
  held_ = false;
  const int a = kHomeOrder[home_order_];
  const AxisConfig& ax = config_.axis[a];
  switch (stage_) {
    case Stage::kPreBackoff:
      step(a, false, true);
      if (--home_count_ <= 0) begin_seek(a);
      break;
    case Stage::kSeek:
      if (hal_.limit_closed(a)) {
        // Where the last homing left this switch in the count: home_backoff steps below 0, and
        // `backlash` more when compensation is on and the seek began with the play on the away
        // side (after a move away from the switch: the seek's first `backlash` steps, counted,
        // only crossed the play, as the last back-off's uncounted ones did). Every switch closes
        // with the play taken up toward it, so the mechanism's play itself cancels out.
        const int32_t comp = (ax.backlash > 0 && seek_dir_ >= 0) ? ax.backlash : 0;
        home_drift_[a] =
            shared_.position[a].load(std::memory_order_relaxed) + ax.home_backoff + comp;
        stage_ = Stage::kBackoff;
        // The carriage closed the switch while pushed toward it, so the gear play is taken up on
        // the switch side. The back-off reverses: its first `backlash` steps only cross the play,
        // with the carriage still at the switch. With compensation on they are added, so that the
        // carriage itself ends home_backoff steps off the switch, which is position 0, with the
        // play on the away side, as the planner assumes after HOME (its last direction +1).
        home_count_ = ax.home_backoff + (ax.backlash > 0 ? ax.backlash : 0);
      } else if (home_count_ >= seek_limit(ax)) {
        raise_alarm(AlarmCode::kHomingFailed, a);
        return;
      } else {
        step(a, true, true);
        ++home_count_;
      }
      break;
    case Stage::kBackoff:
      if (home_count_ > 0) {
        step(a, false, true);
        --home_count_;
      }
      if (home_count_ <= 0) stage_ = Stage::kVerify;
      break;
    case Stage::kVerify:
      if (hal_.limit_closed(a)) {
        raise_alarm(AlarmCode::kSwitchStuck, a);
        return;
      }
      shared_.position[a].store(0, std::memory_order_relaxed);
      if (++home_order_ >= kAxisCount) {
        shared_.alarm.store(0, std::memory_order_release);
        shared_.homed.store(true, std::memory_order_release);
        finish_block();
        next_due_ = now_;
        return;
      }
      begin_home_axis();
      break;
    default:
      break;
  }
  schedule(home_interval_);
}

}  // namespace fw
