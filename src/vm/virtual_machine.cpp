#include "virtual_machine.h"

#include <algorithm>
#include <cmath>

#include "firmware/core/firmware.h"

namespace vm {

namespace {

MechanismParams params_for(const VmOptions& o) {
  const machine::Profile& p = o.profile;
  std::array<double, 3> start = o.start_mm;
  const double defaults[3] = {p.axes[0].travel_mm / 2, p.axes[1].travel_mm / 2, p.pen.up_z_mm / 2};
  for (int a = 0; a < 3; ++a) {
    if (std::isnan(start[a])) start[a] = defaults[a];
  }
  MechanismParams m = mechanism_params(p, start, o.stop_margin_mm);
  if (!o.use_profile_flex) m.flex = o.true_flex;
  return m;
}

uint64_t to_us(double s) {
  return static_cast<uint64_t>(std::llround(s * 1e6));
}

}  // namespace

VirtualMachine::VirtualMachine(VmOptions options)
    : options_(std::move(options)), mechanism_(params_for(options_)), rng_(options_.faults.seed) {
  hal_ = std::make_unique<SimHal>(mechanism_, now_us_, options_.tx_capacity);
  const FaultSpec& f = options_.faults;
  if (f.skip > 0) {
    for (int a = 0; a < 3; ++a) {
      mechanism_.axis(a).set_slip_decider(
          [this] { return std::bernoulli_distribution(options_.faults.skip)(rng_); });
    }
  }
  for (double t : f.reset_at_s) events_.push_back({to_us(t), Event::kReset, 0});
  for (double t : f.close_at_s) events_.push_back({to_us(t), Event::kClose, 0});
  for (const SwitchFault& s : f.switch_at) {
    events_.push_back({to_us(s.at_s), Event::kSwitchOn, s.axis});
    events_.push_back({to_us(s.at_s + s.for_s), Event::kSwitchOff, s.axis});
  }
  std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) {
    return a.at_us > b.at_us;
  });  // soonest last
  for (uint64_t n : f.reset_after_move) move_faults_.push_back({n, false});
  for (uint64_t n : f.close_after_move) move_faults_.push_back({n, true});
  std::stable_sort(move_faults_.begin(), move_faults_.end(),
                   [](const MoveFault& a, const MoveFault& b) { return a.after > b.after; });
  boot();
}

VirtualMachine::~VirtualMachine() = default;

void VirtualMachine::boot() {
  fw::Config config = options_.profile.firmware_config();
  if (options_.compensate_backlash) {
    for (int a = 0; a < 3; ++a) {
      const machine::AxisProfile& ap = options_.profile.axes[a];
      config.axis[a].backlash =
          static_cast<int32_t>(std::lround(ap.backlash_mm * ap.steps_per_mm()));
    }
  }
  firmware_.reset();  // the old firmware lets go of the HAL before the new one takes it
  firmware_ = std::make_unique<fw::Firmware>(*hal_, config);
  firmware_->begin();
  junctions_.forget();  // a new firmware: nothing it executes follows what the old one did
  queue_capacity_ = static_cast<int>(firmware_->queue_free());
  next_service_us_ = now_us_;
  next_poll_us_ = now_us_;
}

void VirtualMachine::reset() {
  motions_before_ += firmware_->stepper().motions_done();
  for (int a = 0; a < 3; ++a) mechanism_.set_coils(a, 0, now_us_);  // pins float: coils off
  hal_->rx().clear();
  hal_->tx().clear();
  ++counts_.resets;
  boot();
}

std::string VirtualMachine::damage(const std::string& bytes) {
  const FaultSpec& f = options_.faults;
  if (f.drop <= 0 && f.corrupt <= 0 && f.dup <= 0) return bytes;
  std::string out;
  out.reserve(bytes.size());
  std::uniform_real_distribution<double> u(0, 1);
  for (char c : bytes) {
    if (u(rng_) < f.drop) {
      ++counts_.bytes_dropped;
      continue;
    }
    if (u(rng_) < f.corrupt) {
      c = static_cast<char>(c ^ (1 << std::uniform_int_distribution<int>(0, 7)(rng_)));
      ++counts_.bytes_corrupted;
    }
    out += c;
    if (u(rng_) < f.dup) {
      out += c;
      ++counts_.bytes_duplicated;
    }
  }
  return out;
}

void VirtualMachine::feed(const std::string& bytes) {
  if (link_closed_) return;  // nobody is listening on a pulled cable
  const std::string in = damage(bytes);
  hal_->rx().insert(hal_->rx().end(), in.begin(), in.end());
  next_poll_us_ = std::min(next_poll_us_, now_us_);
}

std::string VirtualMachine::take_output() {
  std::string out;
  out.swap(hal_->tx());
  return damage(out);
}

uint64_t VirtualMachine::next_event() const {
  uint64_t next = std::min(next_service_us_, next_poll_us_);
  if (!events_.empty()) next = std::min(next, events_.back().at_us);
  return next;
}

void VirtualMachine::apply_due_faults() {
  while (!events_.empty() && events_.back().at_us <= now_us_) {
    const Event e = events_.back();
    events_.pop_back();
    switch (e.kind) {
      case Event::kReset:
        reset();
        break;
      case Event::kClose:
        link_closed_ = true;  // a pulled USB cable: the Pico loses power too
        reset();
        break;
      case Event::kSwitchOn:
        hal_->force_switch(e.axis, 1);
        break;
      case Event::kSwitchOff:
        hal_->force_switch(e.axis, -1);
        break;
    }
  }
}

// Straight after the service() that finished the motion, before a poll() can report it.
void VirtualMachine::apply_move_faults() {
  while (!move_faults_.empty() &&
         motions_before_ + firmware_->stepper().motions_done() >= move_faults_.back().after) {
    if (move_faults_.back().close) link_closed_ = true;
    move_faults_.pop_back();
    reset();
  }
}

void VirtualMachine::step() {
  apply_due_faults();
  if (now_us_ >= next_service_us_) {
    const uint32_t wait = firmware_->service();
    junctions_.observe(firmware_->stepper());
    ++counts_.services;
    next_service_us_ = now_us_ + std::max<uint32_t>(wait, 1);
    apply_move_faults();
  }
  if (now_us_ >= next_poll_us_) {
    const auto free_before = firmware_->queue_free();
    const auto state_before = firmware_->state();
    firmware_->poll();
    ++counts_.polls;
    // Bytes still waiting: the main loop comes straight back, as it would on the Pico.
    next_poll_us_ = now_us_ + (hal_->rx().empty() ? options_.poll_period_us : 20);
    // New work for the step timer: on the Pico poll() re-arms the timer; here, service it now.
    if (firmware_->queue_free() != free_before || firmware_->state() != state_before) {
      next_service_us_ = std::min(next_service_us_, now_us_);
    }
  }
}

void VirtualMachine::run_until(uint64_t t_us) {
  while (true) {
    const uint64_t next = next_event();
    if (next > t_us) break;
    now_us_ = std::max(now_us_, next);
    step();
  }
  now_us_ = std::max(now_us_, t_us);
}

bool VirtualMachine::run_until_output(uint64_t t_us) {
  while (!has_output()) {
    const uint64_t next = next_event();
    if (next > t_us) {
      now_us_ = std::max(now_us_, t_us);
      return false;
    }
    now_us_ = std::max(now_us_, next);
    step();
  }
  return true;
}

bool VirtualMachine::idle() const {
  if (!hal_->rx().empty()) return false;
  const fw::State s = firmware_->state();
  if (s == fw::State::kAlarm) return true;
  return s == fw::State::kIdle && static_cast<int>(firmware_->queue_free()) >= queue_capacity_;
}

bool VirtualMachine::skip_quiet_until(uint64_t t_us) {
  if (!hal_->rx().empty() || !firmware_->quiet()) return false;
  uint64_t to = t_us;
  if (!events_.empty()) to = std::min(to, events_.back().at_us);
  if (to <= now_us_) return false;
  // The polls and services skipped stay due: the next run_until() runs each once, at the new time.
  counts_.waited_us += to - now_us_;
  now_us_ = to;
  return true;
}

bool VirtualMachine::run_until_idle(uint64_t max_us) {
  const uint64_t end = now_us_ + max_us;
  // Idle only counts once a poll has run while idle: the DONE of the last move is then sent.
  bool was_idle = false;
  uint64_t polls_when_idle = 0;
  while (true) {
    if (!idle()) {
      was_idle = false;
    } else if (!was_idle) {
      was_idle = true;
      polls_when_idle = counts_.polls;
    } else if (counts_.polls > polls_when_idle) {
      return true;
    }
    const uint64_t next = next_event();
    if (next > end) {
      now_us_ = std::max(now_us_, end);
      return idle();
    }
    now_us_ = std::max(now_us_, next);
    step();
  }
}

VmStats VirtualMachine::stats() const {
  VmStats s = counts_;
  s.mechanism = mechanism_.stats();
  s.junctions = junctions_.stats();
  s.now_us = now_us_;
  s.bytes_in = hal_->bytes_read();
  s.bytes_out = hal_->bytes_written();
  return s;
}

}  // namespace vm
