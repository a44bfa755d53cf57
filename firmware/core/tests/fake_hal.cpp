#include "fake_hal.h"

#include <algorithm>

#include "firmware/core/coils.h"

namespace fwtest {

namespace {

int phase_of(uint8_t bits) {
  for (int i = 0; i < 8; ++i) {
    if (fw::kHalfStepPattern[i] == bits) return i;
  }
  return -1;
}

}  // namespace

FakeMachine::FakeMachine(const fw::Config& config)
    : config_(config), fw_(std::make_unique<fw::Firmware>(*this, config_)) {}

void FakeMachine::set_coils(int axis, uint8_t bits) {
  if (axis < 0 || axis > 2) {
    faults_.push_back("set_coils on axis " + std::to_string(axis));
    return;
  }
  const uint8_t old = coils_[axis];
  coils_[axis] = bits;
  if (bits == old) return;
  if (bits == 0) return;  // off; the phase is remembered in last_phase_
  const int phase = phase_of(bits);
  if (phase < 0) {
    faults_.push_back("illegal coil pattern " + std::to_string(bits));
    return;
  }
  if (old == 0) {  // energising: must be the phase the motor was left in
    ++energised_[axis];
    if (last_phase_[axis] >= 0 && last_phase_[axis] != phase) {
      faults_.push_back("axis " + std::to_string(axis) + " re-energised on another phase");
    }
    last_phase_[axis] = phase;
    return;
  }
  const int diff = (phase - last_phase_[axis] + 8) % 8;
  if (diff == 1 || diff == 7) {
    const int dir = diff == 1 ? 1 : -1;
    physical_[axis] += dir;
    carriage_[axis] = std::clamp(carriage_[axis], physical_[axis] - play_[axis], physical_[axis]);
    steps_[axis].push_back({now_, dir});
  } else {
    faults_.push_back("axis " + std::to_string(axis) + " skipped phases");
  }
  last_phase_[axis] = phase;
}

bool FakeMachine::limit_closed(int axis) {
  if (forced_[axis] >= 0) return forced_[axis] == 1;
  return carriage_[axis] <= switch_at_[axis];
}

int FakeMachine::serial_read() {
  if (input_.empty()) return -1;
  const int b = input_.front();
  input_.pop_front();
  return b;
}

size_t FakeMachine::serial_write(const uint8_t* data, size_t len) {
  const size_t n = std::min(len, write_limit_);
  for (size_t i = 0; i < n; ++i) {
    if (data[i] == '\n') {
      lines_.push_back(rx_);
      rx_.clear();
    } else {
      rx_.push_back(static_cast<char>(data[i]));
    }
  }
  return n;
}

void FakeMachine::boot() {
  fw_->begin();
  next_service_ = next_poll_ = now64_;
}

void FakeMachine::tick() {
  // One event: whichever of service() and poll() is due first.
  const uint64_t t = std::min(next_service_, next_poll_);
  advance_to(t);
  if (next_service_ <= next_poll_) {
    next_service_ = now64_ + fw_->service();
    if (on_service) on_service();
  } else {
    fw_->poll();
    next_poll_ = now64_ + kPollUs;
  }
}

void FakeMachine::advance_to(uint64_t t) {
  if (t > now64_) now64_ = t;
  now_ = static_cast<uint32_t>(now64_);
}

void FakeMachine::run_for(uint64_t us) {
  const uint64_t end = now64_ + us;
  while (std::min(next_service_, next_poll_) <= end) tick();
  advance_to(end);
}

bool FakeMachine::run_until(const std::function<bool()>& pred, uint64_t timeout_us) {
  const uint64_t end = now64_ + timeout_us;
  while (!pred()) {
    if (std::min(next_service_, next_poll_) > end) return false;
    tick();
  }
  return true;
}

std::string FakeMachine::next_line(uint64_t timeout_us) {
  if (!run_until([this] { return !lines_.empty(); }, timeout_us)) return "";
  std::string line = lines_.front();
  lines_.pop_front();
  return line;
}

std::vector<std::string> FakeMachine::wait_done(int count, uint64_t timeout_us) {
  std::vector<std::string> seen;
  int done = 0;
  while (done < count) {
    std::string line = next_line(timeout_us);
    if (line.empty()) break;
    if (line.rfind("DONE", 0) == 0) ++done;
    seen.push_back(line);
  }
  return seen;
}

void FakeMachine::home() {
  send("HOME");
  wait_done(1);
}

}  // namespace fwtest
