#include "firmware.h"

namespace fw {

const char kFirmwareVersion[] = "0.1.0";

namespace {
const char kAxisNames[kAxisCount] = {'X', 'Y', 'Z'};
}

const char* state_name(State s) {
  switch (s) {
    case State::kIdle:
      return "IDLE";
    case State::kHoming:
      return "HOMING";
    case State::kMoving:
      return "MOVING";
    case State::kPaused:
      return "PAUSED";
    case State::kAlarm:
      return "ALARM";
  }
  return "IDLE";
}

Firmware::Firmware(Hal& hal, const Config& config)
    : hal_(hal),
      config_(config),
      stepper_(hal, config_, queue_, events_, shared_),
      planner_(config_, queue_) {
  shared_.coil_idle_off_ms.store(config_.coil_idle_off_ms, std::memory_order_relaxed);
}

void Firmware::begin() {
  stepper_.begin();
  reset_planner();
  LineText banner;
  banner.add("READY PENSCRIPT ").add(kFirmwareVersion).ufield("QUEUE", kQueueCapacity);
  emit(banner);
  flush_output();
}

State Firmware::state() const {
  if (shared_.alarm.load(std::memory_order_acquire) != 0) return State::kAlarm;
  if (shared_.hold.load(std::memory_order_relaxed)) return State::kPaused;
  const uint8_t busy = shared_.busy.load(std::memory_order_acquire);
  if (busy == 1 + static_cast<uint8_t>(BlockKind::kHome)) return State::kHoming;
  if (busy != 0 || queue_.used() != 0) return State::kMoving;
  return State::kIdle;
}

bool Firmware::quiet() const {
  return shared_.busy.load(std::memory_order_acquire) == 0 && queue_.used() == 0 &&
         events_.peek() == nullptr && out_head_ == out_tail_ && !stop_pending_ && !listing_;
}

int32_t Firmware::position(int axis) const {
  if (axis < 0 || axis >= kAxisCount) return 0;
  return shared_.position[axis].load(std::memory_order_relaxed);
}

void Firmware::reset_planner() {
  int32_t pos[kAxisCount];
  int8_t dir[kAxisCount];
  for (int a = 0; a < kAxisCount; ++a) {
    pos[a] = shared_.position[a].load(std::memory_order_relaxed);
    dir[a] = shared_.last_dir[a].load(std::memory_order_relaxed);
  }
  planner_.reset(pos, dir);
}

void Firmware::poll() {
  flush_output();
  drain_events();
  continue_listing();
  for (int n = 0; n < kMaxBytesPerPoll && !stop_pending_ && !listing_ && output_free() >= kReserve;
       ++n) {
    const int byte = hal_.serial_read();
    if (byte < 0) break;
    const LineReader::Status status = reader_.feed(static_cast<uint8_t>(byte));
    if (status == LineReader::Status::kPending) continue;
    handle_line(status);
    drain_events();  // before anything else is queued, so the event ring can never fill
    continue_listing();
  }
  flush_output();
}

void Firmware::drain_events() {
  while (const Event* e = events_.peek()) {
    LineText line;
    switch (e->kind) {
      case Event::Kind::kDone:
        if (e->checked) {
          // The skipped-step check of a HOME on a homed machine, just before its DONE.
          line.add("DRIFT").ufield("ID", e->id);
          for (int a = 0; a < kAxisCount; ++a) {
            const char key[2] = {kAxisNames[a], '\0'};
            line.field(key, e->drift[a]);
          }
          line.add('\n');
        }
        line.add("DONE").ufield("ID", e->id).ufield("FREE", queue_.free_slots());
        break;
      case Event::Kind::kAlarm:
        line.add("ALARM ").add_uint(e->code).add(' ');
        line.add(alarm_text(static_cast<AlarmCode>(e->code))).add(' ').add(kAxisNames[e->axis % 3]);
        break;
      case Event::Kind::kStopped:
        line.add("OK").ufield("FREE", queue_.free_slots());
        break;
    }
    if (output_free() < line.size() + 1) return;  // later, once the port has taken some
    const Event event = *e;
    Event discard;
    events_.pop(discard);
    emit(line);
    if (event.kind == Event::Kind::kAlarm) {
      // Everything queued was discarded; only HOME is accepted until one succeeds.
      shared_.hold.store(false, std::memory_order_relaxed);
      planned_homed_ = false;
      reset_planner();
    } else if (event.kind == Event::Kind::kStopped && stop_pending_) {
      stop_pending_ = false;
      shared_.hold.store(false, std::memory_order_relaxed);
      reset_planner();           // the queue is empty; plan on from where the machine came to rest
      planned_homed_ = homed();  // a HOME that was discarded or cut short homed nothing
      if (stop_numbered_) {
        last_line_ = stop_number_;
        expected_line_ = stop_number_ + 1;
        last_reply_ = line;
        last_was_listing_ = false;
      }
    }
  }
}

void Firmware::emit(const LineText& line) {
  for (size_t i = 0; i < line.size(); ++i) {
    out_[out_head_++ % kOutputCapacity] = static_cast<uint8_t>(line.data()[i]);
  }
  out_[out_head_++ % kOutputCapacity] = '\n';
}

void Firmware::flush_output() {
  while (out_tail_ != out_head_) {
    const uint32_t start = out_tail_ % kOutputCapacity;
    uint32_t len = out_head_ - out_tail_;
    if (start + len > kOutputCapacity) len = kOutputCapacity - start;  // up to the wrap
    const size_t taken = hal_.serial_write(out_ + start, len);
    if (taken == 0) return;
    out_tail_ += static_cast<uint32_t>(taken > len ? len : taken);
  }
}

void Firmware::reply_error(ErrorCode code, bool resend) {
  LineText line;
  line.add("ERR ").add_uint(static_cast<uint8_t>(code)).add(' ').add(error_text(code));
  if (resend) line.ufield("RESEND", expected_line_);
  emit(line);
}

void Firmware::reply(const LineText& text, bool numbered, uint32_t number) {
  emit(text);
  if (numbered) {
    last_line_ = number;
    expected_line_ = number + 1;
    last_reply_ = text;
    last_was_listing_ = false;
  }
}

uint32_t Firmware::take_id(bool numbered, uint32_t number) {
  if (!numbered) return next_id_++;
  next_id_ = number + 1;
  return number;
}

void Firmware::handle_line(LineReader::Status status) {
  // A faulty line that began like a numbered one asks for a resend, like a bad checksum.
  const char* raw = reader_.line();
  const bool looked_numbered =
      reader_.length() >= 2 && (raw[0] == 'N' || raw[0] == 'n') && raw[1] >= '0' && raw[1] <= '9';
  if (status == LineReader::Status::kTooLong)
    return reply_error(ErrorCode::kLineTooLong, looked_numbered);
  if (status == LineReader::Status::kBadCharacter) {
    return reply_error(ErrorCode::kBadCharacter, looked_numbered);
  }

  const Envelope env = open_envelope(reader_.line(), reader_.length());
  if (env.outcome == Envelope::Outcome::kBadChecksum)
    return reply_error(ErrorCode::kBadChecksum, true);
  if (env.outcome == Envelope::Outcome::kBadLineNumber) {
    return reply_error(ErrorCode::kBadLineNumber, true);
  }
  const bool numbered = env.outcome == Envelope::Outcome::kNumbered;
  if (numbered) {
    if (last_line_ != 0 && env.number == last_line_) {
      // A resend of a line already done: answer again, do not run it twice.
      if (last_was_listing_) return start_listing(false, 0);
      emit(last_reply_);
      return;
    }
    if (env.number != expected_line_) return reply_error(ErrorCode::kBadLineNumber, true);
  }

  const ParseResult parsed = parse_command(env.body, env.body_len);
  if (parsed.outcome == ParseResult::Outcome::kEmpty) {
    if (numbered) reply_error(ErrorCode::kUnknownCommand, false);  // "N5 *cs" carries nothing
    return;
  }
  if (parsed.outcome == ParseResult::Outcome::kError) return reply_error(parsed.error, false);
  if (parsed.command.kind == CommandKind::kConfig) {
    return configure(parsed.command, env.body, env.body_len, numbered, env.number);
  }
  execute(parsed.command, numbered, env.number);
}

void Firmware::configure(const Command& cmd, const char* body, size_t body_len, bool numbered,
                         uint32_t number) {
  if (cmd.args_pos >= body_len) return start_listing(numbered, number);
  // Only at rest with nothing queued: the step generator reads the settings while it executes a
  // block, and the blocks already planned were planned with the old ones.
  if (shared_.busy.load(std::memory_order_acquire) != 0 || queue_.used() != 0) {
    return reply_error(ErrorCode::kNotAtRest, false);
  }
  const SettingsOutcome r = apply_settings(body, body_len, cmd.args_pos, config_);
  switch (r.kind) {
    case SettingsOutcome::Kind::kApplied:
      break;
    case SettingsOutcome::Kind::kMalformed:
      return reply_error(ErrorCode::kUnexpectedArgument, false);
    case SettingsOutcome::Kind::kUnknown:
      return reply_setting_error(ErrorCode::kUnknownSetting, r);
    case SettingsOutcome::Kind::kBadValue:
      return reply_setting_error(ErrorCode::kBadValue, r);
    case SettingsOutcome::Kind::kRepeated:
      return reply_setting_error(ErrorCode::kRepeatedSetting, r);
  }
  shared_.coil_idle_off_ms.store(config_.coil_idle_off_ms, std::memory_order_relaxed);
  reset_planner();  // plan on from rest, with the new limits
  LineText text;
  text.add("OK").ufield("FREE", queue_.free_slots());
  reply(text, numbered, number);
}

void Firmware::reply_setting_error(ErrorCode code, const SettingsOutcome& outcome) {
  LineText line;
  line.add("ERR ").add_uint(static_cast<uint8_t>(code)).add(' ').add(error_text(code)).add(' ');
  for (size_t i = 0; i < outcome.name_len; ++i) {
    const char c = outcome.name[i];
    line.add((c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c);
  }
  if (code == ErrorCode::kBadValue) format_range(outcome.index, line.add(' '));
  emit(line);
}

void Firmware::start_listing(bool numbered, uint32_t number) {
  listing_ = true;
  listing_next_ = 0;
  if (numbered) {
    last_line_ = number;
    expected_line_ = number + 1;
    last_was_listing_ = true;
  }
  continue_listing();
}

void Firmware::continue_listing() {
  while (listing_) {
    LineText line;
    if (listing_next_ < setting_count()) {
      format_setting(config_, listing_next_, line);
    } else {
      line.add("OK").ufield("FREE", queue_.free_slots());
    }
    if (output_free() < line.size() + 1) flush_output();
    if (output_free() < line.size() + 1) return;  // the rest at a later poll
    emit(line);
    if (++listing_next_ > setting_count()) listing_ = false;
  }
}

void Firmware::execute(const Command& cmd, bool numbered, uint32_t number) {
  LineText text;
  const bool alarm = shared_.alarm.load(std::memory_order_acquire) != 0;
  switch (cmd.kind) {
    case CommandKind::kHome:
    case CommandKind::kMotorsOff: {
      if (queue_full()) return reply_error(ErrorCode::kQueueFull, false);
      const uint32_t id = take_id(numbered, number);
      if (cmd.kind == CommandKind::kHome) {
        planner_.add_home(id);
        planned_homed_ = true;
      } else {
        planner_.add_motors_off(id);
        planned_homed_ = false;
      }
      text.add("OK").ufield("ID", id).ufield("FREE", queue_.free_slots());
      return reply(text, numbered, number);
    }
    case CommandKind::kMove: {
      if (alarm) return reply_error(ErrorCode::kAlarmActive, false);
      if (!planned_homed_) return reply_error(ErrorCode::kNotHomed, false);
      int32_t target[kAxisCount];
      for (int a = 0; a < kAxisCount; ++a) {
        target[a] = cmd.has_axis[a] ? cmd.target[a] : planner_.target(a);
        if (target[a] < 0 || target[a] > config_.axis[a].max_position) {
          return reply_error(ErrorCode::kOutOfRange, false);
        }
      }
      if (queue_full()) return reply_error(ErrorCode::kQueueFull, false);
      const uint32_t id = take_id(numbered, number);
      planner_.add_move(id, target, cmd.has_feed ? static_cast<uint32_t>(cmd.feed) : 0);
      text.add("OK").ufield("ID", id).ufield("FREE", queue_.free_slots());
      return reply(text, numbered, number);
    }
    case CommandKind::kStatus: {
      text.add("STATUS ").add(state_name(state()));
      for (int a = 0; a < kAxisCount; ++a) {
        const char key[2] = {kAxisNames[a], '\0'};
        text.field(key, position(a));
      }
      text.ufield("FREE", queue_.free_slots()).ufield("HOMED", homed() ? 1 : 0);
      text.add("\nOK").ufield("FREE", queue_.free_slots());
      return reply(text, numbered, number);
    }
    case CommandKind::kLimits: {
      uint32_t rate = config_.axis[0].max_rate, accel = config_.axis[0].accel;
      text.add("LIMITS");
      for (int a = 0; a < kAxisCount; ++a) {
        const char key[2] = {kAxisNames[a], '\0'};
        text.field(key, config_.axis[a].max_position);
        if (config_.axis[a].max_rate < rate) rate = config_.axis[a].max_rate;
        if (config_.axis[a].accel < accel) accel = config_.axis[a].accel;
      }
      text.ufield("RATE", rate).ufield("ACCEL", accel).ufield("QUEUE", kQueueCapacity);
      text.add("\nOK").ufield("FREE", queue_.free_slots());
      return reply(text, numbered, number);
    }
    case CommandKind::kPause:
    case CommandKind::kResume:
      shared_.hold.store(cmd.kind == CommandKind::kPause, std::memory_order_release);
      text.add("OK").ufield("FREE", queue_.free_slots());
      return reply(text, numbered, number);
    case CommandKind::kConfig:
      return configure(cmd, "", 0, numbered, number);  // not reached: handle_line calls it
    case CommandKind::kStop:
      // The OK comes once the machine is at rest and the queue is empty (drain_events).
      stop_pending_ = true;
      stop_numbered_ = numbered;
      stop_number_ = number;
      shared_.stop_seq.store(shared_.stop_seq.load(std::memory_order_relaxed) + 1,
                             std::memory_order_release);
      return;
  }
}

}  // namespace fw
