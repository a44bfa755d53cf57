// The virtual machine: the real firmware core (fw::Firmware) running against a simulated mechanism
// on a simulated clock. Time only moves when asked (run_until...), from one firmware deadline to
// the next, so a page that takes minutes on the machine simulates in about a second.
#pragma once
#include <stdint.h>

#include <array>
#include <memory>
#include <random>
#include <string>

#include "faults.h"
#include "ink/ink.h"
#include "junction_meter.h"
#include "machine/profile.h"
#include "mechanism.h"
#include "sim_hal.h"

namespace fw {
class Firmware;
}

namespace vm {

struct VmOptions {
  machine::Profile profile;
  // Carriage at power-on in machine mm; NaN means the default: mid-travel in X and Y, Z halfway to
  // the pen-up height, so that homing has work to do on every axis.
  std::array<double, 3> start_mm = {NAN, NAN, NAN};
  // The paper's true flex; by default the profile's z_compensation (a perfectly calibrated
  // machine).
  bool use_profile_flex = true;
  machine::ZCompensation true_flex;
  bool compensate_backlash = false;  // let the firmware take up the profile's backlash
  double stop_margin_mm = 3;         // the frame's hard stops, beyond the switch and the travel
  uint32_t poll_period_us = 250;     // how often the firmware's main loop runs poll() when idle
  size_t tx_capacity = 4096;         // the USB transmit FIFO, in bytes
  FaultSpec faults;
};

struct VmStats {
  MechanismStats mechanism;
  uint64_t now_us = 0;
  uint64_t polls = 0, services = 0;
  uint64_t bytes_in = 0, bytes_out = 0;
  uint64_t resets = 0;
  // Simulated time jumped over while the machine waited for its host (skip_quiet_until): now_us
  // less this is the time the machine itself needed, however late its host was.
  uint64_t waited_us = 0;
  uint64_t bytes_dropped = 0, bytes_corrupted = 0, bytes_duplicated = 0;
  JunctionStats junctions;  // since boot or the last clear_junctions()
};

class VirtualMachine {
 public:
  explicit VirtualMachine(VmOptions options);
  ~VirtualMachine();
  VirtualMachine(const VirtualMachine&) = delete;
  VirtualMachine& operator=(const VirtualMachine&) = delete;

  // Bytes from the host; the firmware reads them on its next poll.
  void feed(const std::string& bytes);
  // Everything the firmware has sent since the last call.
  std::string take_output();
  bool has_output() const { return !hal_->tx().empty(); }

  // Advance simulated time to t_us (absolute), running the firmware on the way.
  void run_until(uint64_t t_us);
  // Advance until the firmware has sent something or t_us is reached; true if there is output.
  bool run_until_output(uint64_t t_us);
  // Advance until the machine is idle (see idle()) or max_us more have passed; true if idle.
  bool run_until_idle(uint64_t max_us = 3600ull * 1000000);
  // Nothing to do: all input read, the queue empty, the firmware at rest (or in alarm).
  bool idle() const;
  // When nothing can happen before the host sends a byte (all input read, the firmware quiet, no
  // fault due), moves the clock straight to t_us (or to the next fault) instead of polling
  // through the wait, and returns true; otherwise does nothing and returns false. For a machine
  // served in real time (pty_server.h), which would otherwise spend a core waiting at high speed.
  bool skip_quiet_until(uint64_t t_us);
  uint64_t now_us() const { return now_us_; }

  // A firmware reset (the Pico's RUN pin): coils off, the banner again, the position lost. The
  // carriage stays where it physically is.
  void reset();
  // The port has gone away (close-at fault); a client reopening the port calls reopen().
  bool link_closed() const { return link_closed_; }
  void reopen() { link_closed_ = false; }

  // Test hooks: a switch forced closed (1), open (0) or left to the mechanism (-1); a carriage
  // moved by hand to machine mm.
  void force_switch(int axis, int state) { hal_->force_switch(axis, state); }
  void place(int axis, double carriage_mm) { mechanism_.place(axis, carriage_mm, now_us_); }

  ink::Ink trace() const { return mechanism_.trace(); }
  void clear_trace() { mechanism_.clear_trace(); }
  void clear_junctions() { junctions_.clear(); }
  uint64_t trace_revision() const { return mechanism_.trace_revision(); }
  VmStats stats() const;
  const Mechanism& mechanism() const { return mechanism_; }
  const fw::Firmware& firmware() const { return *firmware_; }
  const VmOptions& options() const { return options_; }
  int queue_capacity() const { return queue_capacity_; }

 private:
  void boot();
  void step();  // runs everything due at now_us_
  uint64_t next_event() const;
  void apply_due_faults();
  std::string damage(const std::string& bytes);  // byte faults, one direction

  VmOptions options_;
  uint64_t now_us_ = 0;
  Mechanism mechanism_;
  std::unique_ptr<SimHal> hal_;
  std::unique_ptr<fw::Firmware> firmware_;
  int queue_capacity_ = 0;
  uint64_t next_service_us_ = 0, next_poll_us_ = 0;
  bool link_closed_ = false;
  std::mt19937_64 rng_;
  // Time-ordered fault events not yet applied: (time, kind, axis).
  struct Event {
    uint64_t at_us;
    enum Kind { kReset, kClose, kSwitchOn, kSwitchOff } kind;
    int axis;
  };
  std::vector<Event> events_;
  // Faults placed by move number (FaultSpec::reset_after_move), soonest last, and the motions
  // finished by the firmwares before the one now running (a reset starts a new count).
  struct MoveFault {
    uint64_t after;
    bool close;
  };
  std::vector<MoveFault> move_faults_;
  uint64_t motions_before_ = 0;
  void apply_move_faults();
  VmStats counts_;
  JunctionMeter junctions_;
};

}  // namespace vm
