// A simulated machine around the firmware core for the tests: a microsecond clock that calls
// service() exactly when it asked and poll() every kPollUs, three axes whose coil patterns are
// decoded into physical steps (an illegal pattern change is recorded as a fault), limit switches
// that close when an axis reaches its switch position, and a serial port in both directions.
#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "firmware/core/firmware.h"

namespace fwtest {

struct StepRecord {
  uint32_t t_us;
  int dir;  // +1 / -1
};

class FakeMachine : public fw::Hal {
 public:
  static constexpr uint32_t kPollUs = 200;

  explicit FakeMachine(const fw::Config& config = fw::protocol_test_config());

  // --- fw::Hal ---
  void set_coils(int axis, uint8_t in_bits) override;
  bool limit_closed(int axis) override;
  uint32_t micros() override { return now_; }
  int serial_read() override;
  size_t serial_write(const uint8_t* data, size_t len) override;

  fw::Firmware& firmware() { return *fw_; }
  const fw::Config& config() const { return config_; }

  // Power on: begin() and the banner.
  void boot();
  void send(const std::string& line) { send_raw(line + "\n"); }
  void send_raw(const std::string& bytes) {
    input_.insert(input_.end(), bytes.begin(), bytes.end());
  }

  // Simulated time.
  void run_for(uint64_t us);
  // Runs until pred() holds (checked after every event) or timeout; true if it held.
  bool run_until(const std::function<bool()>& pred, uint64_t timeout_us);
  // The next complete line from the firmware, waiting up to timeout_us; "" if none came.
  std::string next_line(uint64_t timeout_us = 2000000);
  // Sends a line and returns the next line of reply.
  std::string command(const std::string& line, uint64_t timeout_us = 2000000) {
    send(line);
    return next_line(timeout_us);
  }
  // Waits for `count` DONE lines, skipping (and returning) whatever else comes.
  std::vector<std::string> wait_done(int count, uint64_t timeout_us = 60000000);
  size_t pending_lines() const { return lines_.size(); }
  // Sends HOME and waits for its DONE; the machine is then homed at physical = switch + backoff.
  void home();

  // --- the simulated mechanism ---
  // `physical` is the motor's position in steps; `carriage` the carriage's, which lags it by up
  // to the gear play (as vm::AxisSim models it): it follows only once the play is taken up.
  int64_t physical(int axis) const { return physical_[axis]; }
  int64_t carriage(int axis) const { return carriage_[axis]; }
  // Puts motor and carriage at `steps`, the play taken up backwards (toward the switch).
  void set_physical(int axis, int64_t steps) { physical_[axis] = carriage_[axis] = steps; }
  void set_play(int axis, int64_t steps) { play_[axis] = steps; }
  // The switch is closed while the carriage is at or below switch_at (unless forced).
  void set_switch_at(int axis, int64_t steps) { switch_at_[axis] = steps; }
  void force_switch(int axis, int state) { forced_[axis] = state; }  // -1 none, 0 open, 1 closed
  void set_write_limit(size_t bytes) { write_limit_ = bytes; }       // per serial_write call
  uint8_t coils(int axis) const { return coils_[axis]; }
  const std::vector<StepRecord>& steps(int axis) const { return steps_[axis]; }
  void clear_steps() {
    for (auto& s : steps_) s.clear();
  }
  const std::vector<std::string>& faults() const { return faults_; }
  int energise_count(int axis) const { return energised_[axis]; }
  uint64_t now64() const { return now64_; }
  // Called after every service() step; tests use it to sample the pen along a path.
  std::function<void()> on_service;

 private:
  void advance_to(uint64_t t);
  void tick();

  fw::Config config_;
  std::unique_ptr<fw::Firmware> fw_;
  uint64_t now64_ = 0;
  uint32_t now_ = 0;
  uint64_t next_service_ = 0, next_poll_ = 0;
  std::deque<uint8_t> input_;
  std::string rx_;
  std::deque<std::string> lines_;
  size_t write_limit_ = 1 << 20;

  int64_t physical_[3] = {30, 30, 30};
  int64_t carriage_[3] = {30, 30, 30};
  int64_t play_[3] = {0, 0, 0};
  int64_t switch_at_[3] = {0, 0, 0};
  int forced_[3] = {-1, -1, -1};
  uint8_t coils_[3] = {0, 0, 0};
  int last_phase_[3] = {-1, -1, -1};  // phase while energised, kept across switch-off
  int energised_[3] = {0, 0, 0};
  std::vector<StepRecord> steps_[3];
  std::vector<std::string> faults_;
};

}  // namespace fwtest
