#include "streamer.h"

#include <algorithm>
#include <sstream>

namespace penscript::link {

namespace {

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

constexpr size_t kMaxLineBytes = 64 * 1024;  // a line longer than this is noise, not the protocol

}  // namespace

Streamer::Streamer(Transport& transport, StreamOptions options)
    : link_(transport),
      options_(std::move(options)),
      rtt_(options_.ack_timeout_floor_s, options_.ack_timeout_s) {}

bool Streamer::next_line(double timeout_s, std::string& line) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    size_t nl;
    while ((nl = buffer_.find('\n')) != std::string::npos) {
      line = trimmed(buffer_.substr(0, nl));
      buffer_.erase(0, nl + 1);
      if (!line.empty()) return true;
    }
    if (buffer_.size() > kMaxLineBytes) {
      throw LinkError("the machine sent " + std::to_string(buffer_.size()) +
                      " bytes without a line end: wrong baud rate or not a penscript firmware?");
    }
    if (attempt == 0) buffer_ += link_.read(timeout_s);
  }
  return false;
}

void Streamer::send(const std::string& line) {
  pending_.push_back(line);
  link_.write(line);
}

std::vector<Message> Streamer::immediate(const std::string& command) {
  const double sent_at = link_.now_s();
  send(command);
  std::vector<Message> before;
  const double deadline = link_.now_s() + options_.reply_timeout_s;
  std::string line;
  while (link_.now_s() < deadline) {
    if (!next_line(0.1, line)) continue;
    Message m = parse_message(line);
    if (m.kind == Message::Kind::kOk || m.kind == Message::Kind::kErr) {
      pending_.pop_front();
      // The first round trips measured (LIMITS at connect): a job's first resync need not wait
      // the ceiling out when its probes come back damaged.
      if (m.exact) rtt_.sample(link_.now_s() - sent_at);
      if (m.kind == Message::Kind::kErr)
        throw LinkError(trimmed(command) + " was refused: " + line);
      return before;
    }
    before.push_back(m);
  }
  pending_.clear();
  throw LinkError("no reply to " + trimmed(command) + " within " +
                  std::to_string(options_.reply_timeout_s) + " s");
}

MachineInfo Streamer::connect() {
  const double t0 = link_.now_s();
  bool probed = false;
  std::string line;
  while (true) {
    if (next_line(0.1, line)) {
      Message m = parse_message(line);
      if (m.kind == Message::Kind::kReady) {
        info_.saw_banner = true;
        info_.version = m.text;
        info_.capacity = m.capacity;
        break;
      }
      if (m.kind == Message::Kind::kStatus && probed) {
        if (m.state != "IDLE" && m.state != "ALARM") {
          throw LinkError("the machine is busy (" + line + "); wait for it, or send STOP");
        }
        if (m.free > 0) info_.capacity = m.free;
        break;
      }
      continue;  // left over from an earlier session
    }
    const double waited = link_.now_s() - t0;
    if (!probed && waited >= options_.status_probe_s) {
      send("STATUS\n");
      probed = true;
    }
    if (waited >= options_.banner_timeout_s) {
      throw LinkError("no answer from the machine within " +
                      std::to_string(static_cast<int>(options_.banner_timeout_s)) +
                      " s (no READY banner, no reply to STATUS): is this a penscript firmware, "
                      "and the right port?");
    }
  }
  // The STATUS probe's own OK (a device that booted late may answer it after its banner).
  if (probed) {
    const double deadline = link_.now_s() + options_.reply_timeout_s;
    while (!pending_.empty() && link_.now_s() < deadline) {
      if (next_line(0.1, line) && parse_message(line).kind == Message::Kind::kOk)
        pending_.pop_front();
    }
    pending_.clear();
  }
  read_limits();
  return info_;
}

void Streamer::read_limits() {
  // Replies carry no checksum, and a LIMITS line that lost a digit on the way still reads as one
  // (and would refuse a job that fits): it counts only when two answers in a row agree.
  std::string previous;
  for (int attempt = 0; attempt < 4; ++attempt) {
    try {
      for (const Message& m : immediate("LIMITS\n")) {
        if (m.kind != Message::Kind::kLimits) continue;
        if (m.line != previous) {
          previous = m.line;
          continue;
        }
        info_.max_x = m.x;
        info_.max_y = m.y;
        info_.max_z = m.z;
        if (m.capacity > 0) info_.capacity = m.capacity;
        return;
      }
    } catch (const LinkError&) {
      // A firmware without LIMITS still streams; only the early limit check is lost.
      break;
    }
  }
}

void Streamer::check_limits(const machine::Job& job) const {
  if (info_.max_x < 0) return;
  const long max[3] = {info_.max_x, info_.max_y, info_.max_z};
  const char* names[3] = {"X", "Y", "Z"};
  for (size_t i = 0; i < job.moves.size(); ++i) {
    const machine::Move& m = job.moves[i];
    const long v[3] = {m.x, m.y, m.z};
    for (int a = 0; a < 3; ++a) {
      if (v[a] >= 0 && v[a] <= max[a]) continue;
      std::ostringstream msg;
      msg << "move " << i + 1 << " (stroke " << m.stroke << ", page " << job.page_x_mm(m) << ", "
          << job.page_y_mm(m) << " mm) targets " << names[a] << ":" << v[a]
          << " steps, beyond the machine's own limit " << names[a] << ":" << max[a]
          << " (LIMITS): the profile does not match this machine; nothing was sent";
      throw LinkError(msg.str());
    }
  }
}

bool HomeCheck::lost_steps() const {
  for (long d : drift) {
    if (d > kToleranceSteps || d < -kToleranceSteps) return true;
  }
  return false;
}

std::string HomeCheck::text() const {
  static const char kAxis[3] = {'X', 'Y', 'Z'};
  std::string lost, fine;
  for (int a = 0; a < 3; ++a) {
    const long d = drift[a];
    const long n = d < 0 ? -d : d;
    if (n > kToleranceSteps) {
      lost += std::string(lost.empty() ? "" : "; ") + kAxis[a] + " lost " + std::to_string(n) +
              " steps (the carriage was " + std::to_string(n) + " steps " +
              (d > 0 ? "nearer its switch" : "further from its switch") +
              " than the firmware believed)";
    } else {
      fine += std::string(fine.empty() ? "" : ", ") + kAxis[a] + " " + std::to_string(d);
    }
  }
  if (lost.empty()) return "no steps lost (" + fine + ")";
  return lost + (fine.empty() ? "" : "; " + fine);
}

}  // namespace penscript::link
