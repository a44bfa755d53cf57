// The serial protocol's input side (docs/protocol.md): a byte-level line reader and the parser of
// one line into a command. Both are plain functions of their input: any byte sequence is safe,
// every refusal has a code, and the reader recovers at the next newline.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "hal.h"

namespace fw {

// Every ERR code the firmware sends; the texts are in error_text() and docs/protocol.md.
enum class ErrorCode : uint8_t {
  kLineTooLong = 1,
  kBadCharacter = 2,
  kUnknownCommand = 3,
  kBadNumber = 4,
  kNumberTooLarge = 5,
  kRepeatedAxis = 6,
  kEmptyMove = 7,
  kUnexpectedArgument = 8,
  kQueueFull = 9,
  kNotHomed = 10,
  kOutOfRange = 11,
  kAlarmActive = 12,
  kBadChecksum = 13,
  kBadLineNumber = 14,
  kBadSpeed = 15,
  // CONFIG (settings.h); each reply names the setting after the text.
  kUnknownSetting = 16,
  kBadValue = 17,
  kNotAtRest = 18,
  kRepeatedSetting = 19,
};
const char* error_text(ErrorCode code);

// Every ALARM code; texts in alarm_text() and docs/protocol.md.
enum class AlarmCode : uint8_t {
  kLimitSwitch = 1,   // a switch closed outside homing
  kHomingFailed = 2,  // the switch did not close within travel + margin
  kSwitchStuck = 3,   // the switch stayed closed after the back-off
};
const char* alarm_text(AlarmCode code);

// Splits the byte stream into lines. A finite-state machine over single bytes: it collects a
// line, or (after a fault) skips to the next newline and then reports the fault once.
class LineReader {
 public:
  static constexpr size_t kMaxLine = 96;  // bytes, not counting CR and LF

  enum class Status : uint8_t { kPending, kLine, kTooLong, kBadCharacter };

  // Feeds one byte. kLine: line()/length() hold a complete line (possibly empty). kTooLong and
  // kBadCharacter: a faulty line ended and was discarded. kPending: nothing yet.
  Status feed(uint8_t byte);
  const char* line() const { return buf_; }
  size_t length() const { return len_; }

 private:
  enum class Mode : uint8_t { kCollect, kSkipTooLong, kSkipBadCharacter };
  Mode mode_ = Mode::kCollect;
  char buf_[kMaxLine + 1] = {0};
  size_t len_ = 0;
  bool complete_ = false;  // the last feed() returned a line; the next byte starts a new one
};

enum class CommandKind : uint8_t {
  kHome,
  kMove,
  kStatus,
  kLimits,
  kPause,
  kResume,
  kStop,
  kMotorsOff,
  kConfig,  // no arguments: list the settings; else `name=value` words to set (settings.h)
};

struct Command {
  CommandKind kind = CommandKind::kStatus;
  bool has_axis[kAxisCount] = {false, false, false};
  int32_t target[kAxisCount] = {0, 0, 0};
  bool has_feed = false;
  int32_t feed = 0;  // steps/s of the longest axis
  // CONFIG: where its arguments start in the parsed text (== the text's length when none). They
  // are checked when the command runs, against the settings table (settings.h).
  size_t args_pos = 0;
};

struct ParseResult {
  enum class Outcome : uint8_t { kCommand, kEmpty, kError } outcome = Outcome::kEmpty;
  ErrorCode error = ErrorCode::kUnknownCommand;
  Command command;
};

// One line (without its newline) into a command. Case-insensitive; spaces and tabs separate words.
ParseResult parse_command(const char* text, size_t len);

// The integrity layer: `N<number> <command>*<crc>`, crc = the CRC-32 (crc32.h) of every byte before
// '*', as 8 hex digits.
struct Envelope {
  enum class Outcome : uint8_t {
    kPlain,
    kNumbered,
    kBadChecksum,
    kBadLineNumber
  } outcome = Outcome::kPlain;
  uint32_t number = 0;
  const char* body = nullptr;  // the command inside (the whole line when plain)
  size_t body_len = 0;
};
Envelope open_envelope(const char* text, size_t len);

}  // namespace fw
