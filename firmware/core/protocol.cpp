#include "protocol.h"

#include "crc32.h"

namespace fw {

const char* error_text(ErrorCode code) {
  switch (code) {
    case ErrorCode::kLineTooLong:
      return "line too long";
    case ErrorCode::kBadCharacter:
      return "bad character";
    case ErrorCode::kUnknownCommand:
      return "unknown command";
    case ErrorCode::kBadNumber:
      return "bad number";
    case ErrorCode::kNumberTooLarge:
      return "number too large";
    case ErrorCode::kRepeatedAxis:
      return "repeated axis";
    case ErrorCode::kEmptyMove:
      return "move without an axis";
    case ErrorCode::kUnexpectedArgument:
      return "unexpected argument";
    case ErrorCode::kQueueFull:
      return "queue full";
    case ErrorCode::kNotHomed:
      return "not homed";
    case ErrorCode::kOutOfRange:
      return "target out of range";
    case ErrorCode::kAlarmActive:
      return "alarm, send HOME";
    case ErrorCode::kBadChecksum:
      return "bad checksum";
    case ErrorCode::kBadLineNumber:
      return "bad line number";
    case ErrorCode::kBadSpeed:
      return "bad speed";
    case ErrorCode::kUnknownSetting:
      return "unknown setting";
    case ErrorCode::kBadValue:
      return "bad value";
    case ErrorCode::kNotAtRest:
      return "not at rest";
    case ErrorCode::kRepeatedSetting:
      return "repeated setting";
  }
  return "error";
}

const char* alarm_text(AlarmCode code) {
  switch (code) {
    case AlarmCode::kLimitSwitch:
      return "limit switch";
    case AlarmCode::kHomingFailed:
      return "homing failed, switch not found";
    case AlarmCode::kSwitchStuck:
      return "homing failed, switch stuck";
  }
  return "alarm";
}

LineReader::Status LineReader::feed(uint8_t byte) {
  if (complete_) {
    complete_ = false;
    len_ = 0;
    buf_[0] = '\0';
  }
  if (byte == '\r') return Status::kPending;  // CR LF and bare LF end lines alike
  if (byte == '\n') {
    const Mode ended = mode_;
    mode_ = Mode::kCollect;
    complete_ = true;
    if (ended == Mode::kSkipTooLong) return Status::kTooLong;
    if (ended == Mode::kSkipBadCharacter) return Status::kBadCharacter;
    return Status::kLine;
  }
  if (mode_ != Mode::kCollect) return Status::kPending;  // skipping to the newline
  const bool printable = (byte >= 0x20 && byte <= 0x7e) || byte == '\t';
  if (!printable) {
    mode_ = Mode::kSkipBadCharacter;
  } else if (len_ >= kMaxLine) {
    mode_ = Mode::kSkipTooLong;
  } else {
    buf_[len_++] = static_cast<char>(byte);
    buf_[len_] = '\0';
  }
  return Status::kPending;
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
char upper(char c) {
  return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}
int hex_value(char c) {
  if (is_digit(c)) return c - '0';
  const char u = upper(c);
  return (u >= 'A' && u <= 'F') ? u - 'A' + 10 : -1;
}

struct Word {
  const char* p = nullptr;
  size_t n = 0;
};

// Cuts the next space-separated word off [pos, len); false when none is left.
bool next_word(const char* text, size_t len, size_t& pos, Word& w) {
  while (pos < len && is_space(text[pos])) ++pos;
  if (pos >= len) return false;
  w.p = text + pos;
  while (pos < len && !is_space(text[pos])) ++pos;
  w.n = static_cast<size_t>(text + pos - w.p);
  return true;
}

bool word_is(const Word& w, const char* keyword) {
  size_t i = 0;
  for (; keyword[i] != '\0'; ++i) {
    if (i >= w.n || upper(w.p[i]) != keyword[i]) return false;
  }
  return i == w.n;
}

// A decimal int32 with an optional sign and nothing else.
ParseResult::Outcome parse_int(const char* p, size_t n, int32_t& out, ErrorCode& error) {
  size_t i = 0;
  bool negative = false;
  if (i < n && (p[i] == '+' || p[i] == '-')) negative = p[i++] == '-';
  if (i >= n) {
    error = ErrorCode::kBadNumber;
    return ParseResult::Outcome::kError;
  }
  const uint32_t limit = negative ? 2147483648u : 2147483647u;
  uint32_t value = 0;
  bool too_large = false;
  for (; i < n; ++i) {
    if (!is_digit(p[i])) {
      error = ErrorCode::kBadNumber;
      return ParseResult::Outcome::kError;
    }
    const uint32_t digit = static_cast<uint32_t>(p[i] - '0');
    if (value > (limit - digit) / 10) too_large = true;  // keep scanning: "9999x" is a bad number
    if (!too_large) value = value * 10 + digit;
  }
  if (too_large) {
    error = ErrorCode::kNumberTooLarge;
    return ParseResult::Outcome::kError;
  }
  out = negative ? static_cast<int32_t>(0u - value) : static_cast<int32_t>(value);
  return ParseResult::Outcome::kCommand;
}

ParseResult fail(ErrorCode code) {
  ParseResult r;
  r.outcome = ParseResult::Outcome::kError;
  r.error = code;
  return r;
}

// The arguments of MOVE: `<axis>:<int>` words and an optional `F:<int>`.
ParseResult parse_move(const char* text, size_t len, size_t pos) {
  ParseResult r;
  r.outcome = ParseResult::Outcome::kCommand;
  r.command.kind = CommandKind::kMove;
  Word w;
  bool any_axis = false;
  while (next_word(text, len, pos, w)) {
    if (w.n < 2 || w.p[1] != ':') return fail(ErrorCode::kUnexpectedArgument);
    const char key = upper(w.p[0]);
    int32_t value = 0;
    ErrorCode error = ErrorCode::kBadNumber;
    const bool known = key == 'X' || key == 'Y' || key == 'Z' || key == 'F';
    if (!known) return fail(ErrorCode::kUnexpectedArgument);
    if (parse_int(w.p + 2, w.n - 2, value, error) == ParseResult::Outcome::kError)
      return fail(error);
    if (key == 'F') {
      if (r.command.has_feed) return fail(ErrorCode::kRepeatedAxis);
      if (value <= 0) return fail(ErrorCode::kBadSpeed);
      r.command.has_feed = true;
      r.command.feed = value;
      continue;
    }
    const int axis = key == 'X' ? kX : key == 'Y' ? kY : kZ;
    if (r.command.has_axis[axis]) return fail(ErrorCode::kRepeatedAxis);
    r.command.has_axis[axis] = true;
    r.command.target[axis] = value;
    any_axis = true;
  }
  if (!any_axis) return fail(ErrorCode::kEmptyMove);
  return r;
}

}  // namespace

ParseResult parse_command(const char* text, size_t len) {
  size_t pos = 0;
  Word w;
  if (!next_word(text, len, pos, w)) return ParseResult{};  // empty: no reply at all
  if (word_is(w, "MOVE")) return parse_move(text, len, pos);
  if (word_is(w, "CONFIG")) {
    ParseResult c;
    c.outcome = ParseResult::Outcome::kCommand;
    c.command.kind = CommandKind::kConfig;
    while (pos < len && is_space(text[pos])) ++pos;
    c.command.args_pos = pos;
    return c;
  }

  ParseResult r;
  r.outcome = ParseResult::Outcome::kCommand;
  if (word_is(w, "HOME")) {
    r.command.kind = CommandKind::kHome;
  } else if (word_is(w, "STATUS")) {
    r.command.kind = CommandKind::kStatus;
  } else if (word_is(w, "LIMITS")) {
    r.command.kind = CommandKind::kLimits;
  } else if (word_is(w, "PAUSE")) {
    r.command.kind = CommandKind::kPause;
  } else if (word_is(w, "RESUME")) {
    r.command.kind = CommandKind::kResume;
  } else if (word_is(w, "STOP")) {
    r.command.kind = CommandKind::kStop;
  } else if (word_is(w, "MOTORS")) {
    Word off;
    if (!next_word(text, len, pos, off) || !word_is(off, "OFF")) {
      return fail(ErrorCode::kUnknownCommand);
    }
    r.command.kind = CommandKind::kMotorsOff;
  } else {
    return fail(ErrorCode::kUnknownCommand);
  }
  if (next_word(text, len, pos, w)) return fail(ErrorCode::kUnexpectedArgument);
  return r;
}

Envelope open_envelope(const char* text, size_t len) {
  Envelope e;
  size_t start = 0;
  while (start < len && is_space(text[start])) ++start;
  // A plain line: no N, or an N that does not start a number (no command begins with N today).
  if (start + 1 >= len || upper(text[start]) != 'N' || !is_digit(text[start + 1])) {
    e.body = text;
    e.body_len = len;
    return e;
  }
  size_t i = start + 1;
  uint32_t number = 0;
  for (; i < len && is_digit(text[i]); ++i) {
    const uint32_t digit = static_cast<uint32_t>(text[i] - '0');
    if (number > (0xFFFFFFFFu - digit) / 10) {
      e.outcome = Envelope::Outcome::kBadLineNumber;
      return e;
    }
    number = number * 10 + digit;
  }
  if (i < len && !is_space(text[i]) && text[i] != '*') {
    e.outcome = Envelope::Outcome::kBadLineNumber;  // "N12a HOME"
    return e;
  }
  size_t star = i;
  while (star < len && text[star] != '*') ++star;
  if (star >= len) {
    e.outcome = Envelope::Outcome::kBadChecksum;  // a numbered line must carry a checksum
    return e;
  }
  // Exactly kCrcDigits hex digits (either case) after the star, then only spaces.
  size_t end = len;
  while (end > star + 1 && is_space(text[end - 1])) --end;
  uint32_t given = 0;
  bool digits = end - (star + 1) == kCrcDigits;
  for (size_t k = star + 1; k < end && digits; ++k) {
    const int v = hex_value(text[k]);
    if (v < 0)
      digits = false;
    else
      given = (given << 4) | static_cast<uint32_t>(v);
  }
  if (!digits || given != crc32(text, star)) {
    e.outcome = Envelope::Outcome::kBadChecksum;
    return e;
  }
  e.outcome = Envelope::Outcome::kNumbered;
  e.number = number;
  e.body = text + i;
  e.body_len = star - i;
  return e;
}

}  // namespace fw
