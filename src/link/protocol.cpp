#include "protocol.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "firmware/core/host_contract.h"  // fw::crc32: the same CRC by construction

namespace penscript::link {

namespace {

// Reads "KEY:<int>" into `out` if `token` has that key.
bool field(const std::string& token, const char* key, long& out) {
  const std::string k = std::string(key) + ":";
  if (token.rfind(k, 0) != 0) return false;
  char* end = nullptr;
  const std::string v = token.substr(k.size());
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0') return false;
  out = n;
  return true;
}

// The canonical text of a parsed message, to compare with what came.
std::string canonical(const Message& m) {
  auto f = [](const char* key, long v) { return std::string(" ") + key + ":" + std::to_string(v); };
  switch (m.kind) {
    case Message::Kind::kOk:
      return "OK" + (m.id >= 0 ? f("ID", m.id) : "") + f("FREE", m.free);
    case Message::Kind::kDone:
      return "DONE" + f("ID", m.id) + f("FREE", m.free);
    case Message::Kind::kDrift:
      return "DRIFT" + f("ID", m.id) + f("X", m.x) + f("Y", m.y) + f("Z", m.z);
    case Message::Kind::kStatus:
      return "STATUS " + m.state + f("X", m.x) + f("Y", m.y) + f("Z", m.z) + f("FREE", m.free) +
             f("HOMED", m.homed ? 1 : 0);
    case Message::Kind::kErr: {
      char* end = nullptr;
      const long code = std::strtol(m.code.c_str(), &end, 10);
      if (m.code.empty() || *end != '\0' || error_text(code)[0] == '\0') return "";
      return "ERR " + std::to_string(code) + " " + error_text(code) +
             (m.resend >= 0 ? f("RESEND", m.resend) : "");
    }
    default:
      return "";
  }
}

bool is_state(const std::string& s) {
  return s == "IDLE" || s == "HOMING" || s == "MOVING" || s == "PAUSED" || s == "ALARM";
}

}  // namespace

const char* error_text(long code) {
  // firmware/core/protocol.cpp error_text(); the docs' table.
  static const char* const kText[] = {"",
                                      "line too long",
                                      "bad character",
                                      "unknown command",
                                      "bad number",
                                      "number too large",
                                      "repeated axis",
                                      "move without an axis",
                                      "unexpected argument",
                                      "queue full",
                                      "not homed",
                                      "target out of range",
                                      "alarm, send HOME",
                                      "bad checksum",
                                      "bad line number",
                                      "bad speed"};
  if (code <= 0 || code >= static_cast<long>(sizeof kText / sizeof kText[0])) return "";
  return kText[code];
}

std::string numbered_line(long number, const std::string& command) {
  const std::string body = "N" + std::to_string(number) + " " + command;
  char crc[fw::kCrcDigits + 1];
  std::snprintf(crc, sizeof crc, "%08" PRIX32, fw::crc32(body.data(), body.size()));
  return body + "*" + crc + "\n";
}

Message parse_message(const std::string& line) {
  Message m;
  m.line = line;
  std::istringstream in(line);
  std::string head;
  in >> head;
  if (head == "READY")
    m.kind = Message::Kind::kReady;
  else if (head == "OK")
    m.kind = Message::Kind::kOk;
  else if (head == "DONE")
    m.kind = Message::Kind::kDone;
  else if (head == "STATUS")
    m.kind = Message::Kind::kStatus;
  else if (head == "LIMITS")
    m.kind = Message::Kind::kLimits;
  else if (head == "ERR")
    m.kind = Message::Kind::kErr;
  else if (head == "ALARM")
    m.kind = Message::Kind::kAlarm;
  else if (head == "DRIFT")
    m.kind = Message::Kind::kDrift;
  if (m.kind == Message::Kind::kErr || m.kind == Message::Kind::kAlarm) {
    in >> m.code;
    std::getline(in, m.text);
    if (!m.text.empty() && m.text[0] == ' ') m.text.erase(0, 1);
    if (m.kind == Message::Kind::kErr) {
      const size_t at = m.text.rfind(" RESEND:");
      if (at != std::string::npos && field(m.text.substr(at + 1), "RESEND", m.resend) &&
          m.resend < 0)
        m.resend = -1;
      m.exact = !canonical(m).empty() && canonical(m) == line;
    } else {
      // "ALARM <code> <text> <axis>": the code a number, a known text is not checked (the
      // streamer stops on any ALARM whose head came through).
      char* end = nullptr;
      std::strtol(m.code.c_str(), &end, 10);
      m.exact = !m.code.empty() && *end == '\0';
    }
    return m;
  }
  if (m.kind == Message::Kind::kStatus) in >> m.state;
  if (m.kind == Message::Kind::kReady) {
    std::string product;
    in >> product >> m.text;  // READY PENSCRIPT <version>
  }
  long homed = 0;
  for (std::string tok; in >> tok;) {
    field(tok, "ID", m.id) || field(tok, "FREE", m.free) || field(tok, "QUEUE", m.capacity) ||
        field(tok, "X", m.x) || field(tok, "Y", m.y) || field(tok, "Z", m.z) ||
        (field(tok, "HOMED", homed) && (m.homed = homed != 0, true));
  }
  if (m.kind == Message::Kind::kReady) {
    m.exact = line == "READY PENSCRIPT " + m.text + " QUEUE:" + std::to_string(m.capacity);
  } else if (m.kind == Message::Kind::kStatus) {
    m.exact = is_state(m.state) && canonical(m) == line;
  } else if (m.kind == Message::Kind::kOk || m.kind == Message::Kind::kDone) {
    m.exact = m.free >= 0 && canonical(m) == line;
  } else if (m.kind == Message::Kind::kDrift) {
    m.exact = m.id >= 0 && canonical(m) == line;
  }
  return m;
}

std::string move_line(const machine::Move& move) {
  return "MOVE X:" + std::to_string(move.x) + " Y:" + std::to_string(move.y) +
         " Z:" + std::to_string(move.z) + "\n";
}

std::string lift_line(int32_t z_up_steps) {
  return "MOVE Z:" + std::to_string(z_up_steps) + "\n";
}

}  // namespace penscript::link
