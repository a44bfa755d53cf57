// A stand-in for the firmware behind a Transport, in simulated time, answering as docs/protocol.md
// says: a queue of `capacity` commands, each MOVE taking `move_s` seconds, HOME `home_s`; lines
// reach it `latency_s` after they are written and replies come back as late; numbered lines
// (N<n> ...*<crc>) are checked as the firmware does. It records what a streamer must never do
// (send a queued command into a full queue). The real firmware's own behaviour under faults is
// tested on the virtual machine (src/link/tests/fault_test.cpp).
#pragma once
#include <cctype>
#include <cstdio>
#include <deque>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/core/host_contract.h"
#include "link/transport.h"

namespace link_test {

class FakeFirmware : public link::Transport {
 public:
  int capacity = 8;
  double move_s = 0.02, home_s = 0.5, latency_s = 0.0;
  bool banner = true;     // print READY at start (false: a device that was already running)
  long refuse_move = -1;  // the n-th MOVE (1-based) gets ERR 7 OUT_OF_RANGE
  long limit_x = 1 << 20;
  long alarm_after_moves = -1;   // raise ALARM when this many moves have finished
  long reset_after_moves = -1;   // restart (queue lost, READY again) when this many have finished
  long close_after_moves = -1;   // the port goes away when this many moves have finished
  size_t received_at_reset = 0;  // how many lines had arrived when it restarted

  // What happened.
  std::vector<std::string> received;
  int overflows = 0;  // queued commands that arrived with the queue full
  long max_queued = 0;
  long z = 0;  // Z of the last finished (or current) target
  long moves_finished = 0;

  void write(const std::string& bytes) override {
    if (closed_) throw link::LinkError("fake: port closed");
    for (char c : bytes) {
      partial_ += c;
      if (c == '\n') {
        inbox_.push_back({now_ + latency_s, partial_.substr(0, partial_.size() - 1)});
        partial_.clear();
      }
    }
  }

  std::string read(double timeout_s) override {
    if (closed_) throw link::LinkError("fake: port closed");
    if (!started_) {
      started_ = true;
      if (banner) emit("READY PENSCRIPT 0.1.0-fake QUEUE:" + std::to_string(capacity));
    }
    const double deadline = now_ + timeout_s;
    while (true) {
      std::string out = take_due();
      if (!out.empty()) return out;
      if (now_ >= deadline) return "";
      now_ = std::min(deadline, now_ + 0.001);
      step();
    }
  }

  double now_s() override { return now_; }

 private:
  struct Timed {
    double at;
    std::string text;
  };
  struct Queued {
    long id;
    bool home;
    long z;
  };

  void emit(const std::string& line) { outbox_.push_back({now_ + latency_s, line + "\n"}); }

  std::string take_due() {
    step();
    std::string out;
    while (!outbox_.empty() && outbox_.front().at <= now_ + 1e-12) {
      out += outbox_.front().text;
      outbox_.pop_front();
    }
    return out;
  }

  long free_slots() const { return capacity - static_cast<long>(queue_.size()); }

  void step() {
    while (!inbox_.empty() && inbox_.front().at <= now_ + 1e-12) {
      const std::string line = inbox_.front().text;
      inbox_.pop_front();
      handle(line);
    }
    while (!queue_.empty()) {
      if (busy_until_ < 0) busy_until_ = now_ + (queue_.front().home ? home_s : move_s);
      if (busy_until_ > now_ + 1e-12) break;
      const Queued q = queue_.front();
      queue_.pop_front();
      busy_until_ = -1;
      if (q.z >= 0) z = q.z;
      if (!q.home) ++moves_finished;
      emit("DONE ID:" + std::to_string(q.id) + " FREE:" + std::to_string(free_slots()));
      if (alarm_after_moves >= 0 && moves_finished == alarm_after_moves) {
        queue_.clear();
        alarmed_ = true;
        emit("ALARM 2 LIMIT_HIT limit switch X closed during motion");
      }
      if (reset_after_moves >= 0 && moves_finished == reset_after_moves && !q.home) {
        queue_.clear();
        inbox_.clear();
        received_at_reset = received.size();
        expected_line_ = 1;
        last_line_ = 0;
        emit("READY PENSCRIPT 0.1.0-fake QUEUE:" + std::to_string(capacity));
      }
      if (close_after_moves >= 0 && moves_finished == close_after_moves && !q.home) {
        closed_ = true;
        return;
      }
    }
  }

  // The integrity layer, as firmware/core: false when the line was refused (already answered).
  bool open_envelope(std::string& line, long& number) {
    number = -1;
    if (line.size() < 2 || line[0] != 'N' || !isdigit(static_cast<unsigned char>(line[1])))
      return true;
    const size_t star = line.find('*'), space = line.find(' ');
    char crc[9] = "";
    if (star != std::string::npos)
      std::snprintf(crc, sizeof crc, "%08X", static_cast<unsigned>(fw::crc32(line.data(), star)));
    if (star == std::string::npos || line.substr(star + 1) != crc) {
      emit("ERR 13 bad checksum RESEND:" + std::to_string(expected_line_));
      return false;
    }
    number = std::stol(line.substr(1, space - 1));
    if (last_line_ != 0 && number == last_line_) {
      for (const std::string& r : last_reply_) emit(r);
      return false;
    }
    if (number != expected_line_) {
      emit("ERR 14 bad line number RESEND:" + std::to_string(expected_line_));
      return false;
    }
    line = line.substr(space + 1, star - space - 1);
    return true;
  }

  void reply(long number, std::vector<std::string> lines) {
    for (const std::string& r : lines) emit(r);
    if (number < 0) return;
    last_line_ = number;
    expected_line_ = number + 1;
    last_reply_ = std::move(lines);
  }

  void handle(std::string line) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) return;  // no reply, as firmware/core
    long number = -1;
    if (!open_envelope(line, number)) return;
    received.push_back(line);
    std::istringstream in(line);
    std::string cmd;
    in >> cmd;
    if (cmd == "STATUS") {
      return reply(number, {"STATUS " + std::string(queue_.empty() ? "IDLE" : "MOVING") +
                                " X:0 Y:0 Z:" + std::to_string(z) +
                                " FREE:" + std::to_string(free_slots()) + " HOMED:1",
                            "OK FREE:" + std::to_string(free_slots())});
    }
    if (cmd == "LIMITS") {
      return reply(number, {"LIMITS X:" + std::to_string(limit_x) +
                                " Y:1048576 Z:1048576 RATE:1150 ACCEL:3400 QUEUE:" +
                                std::to_string(capacity),
                            "OK FREE:" + std::to_string(free_slots())});
    }
    if (cmd == "STOP") {
      queue_.clear();
      busy_until_ = -1;
      emit("OK FREE:" + std::to_string(free_slots()));
      return;
    }
    if (cmd != "MOVE" && cmd != "HOME") {
      emit("ERR 3 unknown command");
      return;
    }
    if (alarmed_ && cmd != "HOME") {
      emit("ERR 12 alarm, send HOME");
      return;
    }
    if (free_slots() <= 0) {
      ++overflows;
      emit("ERR 9 queue full");
      return;
    }
    long target_z = -1;
    if (cmd == "MOVE") {
      ++moves_received_;
      if (moves_received_ == refuse_move) {
        emit("ERR 11 target out of range");
        return;
      }
      for (std::string tok; in >> tok;) {
        if (tok.rfind("Z:", 0) == 0) target_z = std::stol(tok.substr(2));
      }
    } else {
      target_z = 0;
    }
    next_id_ = number >= 0 ? number : next_id_ + 1;
    queue_.push_back({next_id_, cmd == "HOME", target_z});
    max_queued = std::max<long>(max_queued, static_cast<long>(queue_.size()));
    reply(number, {"OK ID:" + std::to_string(next_id_) + " FREE:" + std::to_string(free_slots())});
  }

  double now_ = 0, busy_until_ = -1;
  bool started_ = false, alarmed_ = false, closed_ = false;
  long next_id_ = 0, moves_received_ = 0;
  long expected_line_ = 1, last_line_ = 0;
  std::vector<std::string> last_reply_;
  std::string partial_;
  std::deque<Timed> inbox_, outbox_;
  std::deque<Queued> queue_;
};

}  // namespace link_test
