// The host's side of docs/protocol.md: the machine's messages parsed, and the lines the host sends.
#pragma once
#include <string>

#include "link/transport.h"  // also makes penscript::link visible as link::
#include "machine/job.h"

namespace penscript::link {

struct Message {
  // kDrift: "DRIFT ID:<id> X:<dx> Y:<dy> Z:<dz>", a HOME's skipped-step check (x, y, z), just
  // before its DONE, when it began on a homed machine.
  enum class Kind { kReady, kOk, kDone, kStatus, kLimits, kErr, kAlarm, kDrift, kOther };
  Kind kind = Kind::kOther;
  long id = -1;              // ID: on OK/DONE of a queued command
  long free = -1;            // FREE: free queue slots, when the message says
  long capacity = -1;        // QUEUE: on READY and LIMITS
  long x = 0, y = 0, z = 0;  // STATUS position, LIMITS maxima, DRIFT steps
  bool homed = false;
  std::string state;  // STATUS state word
  std::string code;   // ERR/ALARM code
  std::string text;   // ERR/ALARM text; the version on READY
  std::string line;   // the whole line, for messages
  long resend = -1;   // RESEND: on ERR 13/14 (and 1/2 of a numbered line): the line wanted next
  // The line is exactly what the firmware prints for this message (same fields, same order, the
  // error's own text): replies carry no checksum, so a reply damaged on the way must not be read
  // as another one. Only READY, OK, DONE, STATUS, DRIFT, ERR and ALARM lines can be exact.
  bool exact = false;
};

Message parse_message(const std::string& line);
// The firmware's text for an ERR code ("" for a code it does not have), as docs/protocol.md.
const char* error_text(long code);

// The integrity layer: "N<number> <command>*<crc>\n", the crc the CRC-32 of every byte before '*'
// (firmware/core/host_contract.h: the firmware's crc32.h) as 8 upper-case hex digits. `command` has
// no line end.
std::string numbered_line(long number, const std::string& command);

std::string move_line(const machine::Move& move);  // "MOVE X:1 Y:2 Z:3\n"
std::string lift_line(int32_t z_up_steps);         // "MOVE Z:<up>\n"

}  // namespace penscript::link
