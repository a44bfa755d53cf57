// The whole firmware behind one object. A port owns one Firmware and calls:
//   begin()    once at start-up: pins to a safe state, prints the READY banner;
//   poll()     from its main loop, as often as it can: reads serial, parses, plans, reports;
//   service()  when the time it last returned has passed (from a timer interrupt on the Pico,
//              from the simulation loop in the VM): emits due steps and returns the number of
//              microseconds until it next wants to be called (at most 1000, so limit switches are
//              sampled every millisecond).
// poll() and service() may run in different contexts (main loop and interrupt) on the Pico: the
// queue and the event ring between them are single-producer/single-consumer, and every other
// shared field is written by one side only (see shared_state.h).
//
// No heap, no exceptions, no RTTI: every buffer is a member, so a Firmware is a few kilobytes
// and can be a static object.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "block.h"
#include "config.h"
#include "events.h"
#include "hal.h"
#include "planner.h"
#include "protocol.h"
#include "reply_text.h"
#include "settings.h"
#include "shared_state.h"
#include "stepper.h"

namespace fw {

extern const char kFirmwareVersion[];

enum class State : uint8_t { kIdle, kHoming, kMoving, kPaused, kAlarm };
const char* state_name(State s);  // as in STATUS: IDLE, HOMING, MOVING, PAUSED, ALARM

class Firmware {
 public:
  // Output buffer for replies; input is not read while less than kReserve bytes of it are free,
  // so a slow reader of the serial port can never make a reply or a DONE get lost.
  static constexpr size_t kOutputCapacity = 512;
  static constexpr size_t kReserve = 2 * LineText::kCapacity + 4;
  static constexpr int kMaxBytesPerPoll = 128;  // keeps one poll() short

  Firmware(Hal& hal, const Config& config);
  Firmware(const Firmware&) = delete;
  Firmware& operator=(const Firmware&) = delete;

  void begin();
  void poll();
  uint32_t service() { return stepper_.service(); }

  State state() const;
  int32_t position(int axis) const;
  bool homed() const { return shared_.homed.load(std::memory_order_acquire); }
  uint8_t queue_free() const { return static_cast<uint8_t>(queue_.free_slots()); }
  const Stepper& stepper() const { return stepper_; }  // for instruments (see Stepper::block)
  const Config& config() const { return config_; }     // the settings now (CONFIG changes them)
  // Nothing to do until a byte arrives: at rest, nothing queued, no event waiting to be reported
  // and no reply waiting for the port. Time passing changes nothing then, so the virtual machine
  // skips it (vm/virtual_machine.h: skip_quiet_until) where a Pico would just spin.
  bool quiet() const;

 private:
  void drain_events();
  void flush_output();
  size_t output_free() const { return kOutputCapacity - (out_head_ - out_tail_); }
  void emit(const LineText& line);  // one line plus LF; the caller checked output_free()
  void handle_line(LineReader::Status status);
  void execute(const Command& cmd, bool numbered, uint32_t number);
  // CONFIG: lists the settings (no arguments) or sets them; `body` is the command's text.
  void configure(const Command& cmd, const char* body, size_t body_len, bool numbered,
                 uint32_t number);
  void reply_setting_error(ErrorCode code, const SettingsOutcome& outcome);
  // The listing of CONFIG is longer than the output buffer: it goes out a line at a time as the
  // port takes them, and no input is read until its OK is out (as for STOP).
  void start_listing(bool numbered, uint32_t number);
  void continue_listing();
  void reply_error(ErrorCode code, bool resend);
  void reply(const LineText& text, bool numbered, uint32_t number);
  bool queue_full() const { return queue_.free_slots() == 0; }
  uint32_t take_id(bool numbered, uint32_t number);
  void reset_planner();

  Hal& hal_;
  Config config_;
  BlockQueue queue_;
  EventRing events_;
  SharedState shared_;
  Stepper stepper_;
  Planner planner_;
  LineReader reader_;

  uint8_t out_[kOutputCapacity];
  uint32_t out_head_ = 0, out_tail_ = 0;  // main loop only

  uint32_t next_id_ = 1;        // the next queued command's ID
  bool planned_homed_ = false;  // homed once everything queued so far has run
  bool stop_pending_ = false;   // STOP sent to the step generator; its OK waits for kStopped
  bool stop_numbered_ = false;
  uint32_t stop_number_ = 0;
  bool listing_ = false;     // a CONFIG listing is going out
  size_t listing_next_ = 0;  // its next line: a setting's index, setting_count() for the OK

  // The integrity layer.
  uint32_t expected_line_ = 1;     // the next line number accepted
  uint32_t last_line_ = 0;         // the last numbered line answered OK (0 = none yet)
  LineText last_reply_;            // its reply, sent again for a duplicate
  bool last_was_listing_ = false;  // ... unless it was a CONFIG listing: that is listed again
};

// The paper's machine with the shipped profile (profiles/default.json), see config.h.
Config default_config();

}  // namespace fw
