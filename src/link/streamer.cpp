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

// "move 41 of 230 (stroke 3)", or "none (all 230 were done)": where a stopped job stands.
std::string first_undone_text(const machine::Job& job, size_t index) {
  const size_t total = job.moves.size();
  if (index >= total) return "none (all " + std::to_string(total) + " moves were done)";
  return "move " + std::to_string(index + 1) + " of " + std::to_string(total) + " (stroke " +
         std::to_string(job.moves[index].stroke) + ")";
}

}  // namespace

Streamer::Streamer(Transport& transport, StreamOptions options)
    : link_(transport), options_(std::move(options)) {}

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

void Streamer::send(const std::string& line, Sent what, long move) {
  pending_.push_back(Pending{what, move, line});
  link_.write(line);
}

std::vector<Message> Streamer::immediate(const std::string& command) {
  send(command, Sent::kImmediate, -1);
  std::vector<Message> before;
  const double deadline = link_.now_s() + options_.reply_timeout_s;
  std::string line;
  while (link_.now_s() < deadline) {
    if (!next_line(0.1, line)) continue;
    Message m = parse_message(line);
    if (m.kind == Message::Kind::kOk || m.kind == Message::Kind::kErr) {
      pending_.pop_front();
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
      send("STATUS\n", Sent::kImmediate, -1);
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
  try {
    for (const Message& m : immediate("LIMITS\n")) {
      if (m.kind != Message::Kind::kLimits) continue;
      info_.max_x = m.x;
      info_.max_y = m.y;
      info_.max_z = m.z;
      if (m.capacity > 0) info_.capacity = m.capacity;
    }
  } catch (const LinkError&) {
    // A firmware without LIMITS still streams; only the early limit check is lost.
  }
  return info_;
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

StreamResult Streamer::run(const machine::Job& job, const ProgressFn& progress,
                           const std::atomic<bool>* cancel) {
  check_limits(job);
  StreamResult result;
  Progress& p = result.progress;
  p.total = job.moves.size();
  const std::vector<double> lengths = machine::move_lengths_mm(job);
  for (size_t i = 0; i < job.moves.size(); ++i) {
    if (job.moves[i].kind == machine::MoveKind::kDraw) p.total_draw_mm += lengths[i];
  }
  const bool have_times = options_.move_time_s.size() == job.moves.size();
  double total_est = 0, done_est = 0;
  if (have_times) {
    for (double t : options_.move_time_s) total_est += t;
  }

  struct Accepted {
    long id;
    long move;
    Sent what;
  };
  std::deque<Accepted> accepted;                        // queued in the firmware, not finished
  long free = info_.capacity > 0 ? info_.capacity : 1;  // 1 until the first reply says more
  size_t unacked = 0;  // queued commands sent, not yet acknowledged
  size_t next = 0;
  enum class Phase { kStreaming, kStopping, kLifting, kFinished } phase = Phase::kStreaming;
  long lift_id = -1;
  bool homed = false;  // this run's HOME has finished
  const double t0 = link_.now_s();
  double last_heard = t0, probe_sent = -1, stop_deadline = 0;
  pending_.clear();
  bool paused_sent = false;  // the machine was told PAUSE and not RESUME since

  auto report = [&] {
    p.elapsed_s = link_.now_s() - t0;
    if (have_times) {
      // The estimate is a rest-to-rest bound; once a part is done, scale it by how it went.
      const double pace =
          done_est > 0.02 * total_est && p.elapsed_s > 1 ? p.elapsed_s / done_est : 1;
      p.remaining_s = std::max(0.0, (total_est - done_est) * pace);
    }
    if (progress) progress(p);
  };
  auto begin_stop = [&](StreamResult::Outcome outcome, const std::string& why) {
    result.outcome = outcome;
    result.message = why;
    send("STOP\n", Sent::kStop, -1);
    phase = Phase::kStopping;
    stop_deadline = link_.now_s() + options_.stop_timeout_s;
  };

  try {
    if (options_.home) {
      send("HOME\n", Sent::kHome, -1);
      ++unacked;
    }
    while (phase != Phase::kFinished) {
      if (phase == Phase::kStreaming && cancel && cancel->load()) {
        begin_stop(StreamResult::Outcome::kCancelled, "stopped by the user");
      }
      if (phase == Phase::kStreaming && pause_wanted_.load() != paused_sent) {
        paused_sent = !paused_sent;
        send(paused_sent ? "PAUSE\n" : "RESUME\n", Sent::kImmediate, -1);
      }
      if (phase == Phase::kStreaming) {
        bool sent_any = false;
        while (next < job.moves.size() && static_cast<long>(unacked) < free) {
          send(move_line(job.moves[next]), Sent::kMove, static_cast<long>(next));
          if (options_.on_move) options_.on_move(static_cast<long>(next), MoveEvent::kSent);
          ++next;
          ++unacked;
          sent_any = true;
          result.max_in_flight = std::max(result.max_in_flight, unacked + accepted.size());
        }
        p.sent = next;
        if (sent_any) report();
        if (next == job.moves.size() && pending_.empty() && accepted.empty()) break;
      }
      std::string line;
      if (!next_line(0.25, line)) {
        const double now = link_.now_s();
        if (phase == Phase::kStreaming && probe_sent < 0 &&
            now - last_heard > options_.quiet_probe_s) {
          send("STATUS\n", Sent::kImmediate, -1);
          probe_sent = now;
        } else if (probe_sent >= 0 && now - probe_sent > options_.reply_timeout_s) {
          throw LinkError("the machine stopped answering (no reply to STATUS for " +
                          std::to_string(static_cast<int>(options_.reply_timeout_s)) +
                          " s) after " + std::to_string(p.done) + " of " + std::to_string(p.total) +
                          " moves");
        }
        if (phase != Phase::kStreaming && now > stop_deadline) {
          throw LinkError("the machine did not confirm stopping and lifting the pen");
        }
        continue;
      }
      last_heard = link_.now_s();
      probe_sent = -1;  // anything heard means it is alive
      const Message m = parse_message(line);
      switch (m.kind) {
        case Message::Kind::kOk: {
          if (pending_.empty()) break;  // not ours
          const Pending pd = pending_.front();
          pending_.pop_front();
          if (m.free >= 0) free = m.free;
          if (pd.what == Sent::kMove || pd.what == Sent::kHome) {
            --unacked;
            accepted.push_back({m.id, pd.move, pd.what});
            if (pd.what == Sent::kMove && options_.on_move)
              options_.on_move(pd.move, MoveEvent::kAccepted);
          } else if (pd.what == Sent::kStop) {
            accepted.clear();  // the firmware discarded its queue
            unacked = 0;
            if (options_.home && !homed) {
              // Stopped while homing, which lifts the pen first: this job never lowered it, and
              // the firmware takes no MOVE until it is homed again.
              result.message += " (during homing: the pen was never lowered; HOME again first)";
              phase = Phase::kFinished;
              break;
            }
            send(lift_line(options_.pen_up_z), Sent::kLift, -1);
            phase = Phase::kLifting;
          } else if (pd.what == Sent::kLift) {
            lift_id = m.id;
          }
          break;
        }
        case Message::Kind::kDone: {
          if (m.free >= 0) free = m.free;
          if (phase == Phase::kLifting && lift_id >= 0 && m.id >= lift_id) {
            result.pen_lifted = true;
            phase = Phase::kFinished;
            break;
          }
          while (!accepted.empty() && accepted.front().id <= m.id) {
            const Accepted a = accepted.front();
            accepted.pop_front();
            if (a.what == Sent::kHome) homed = true;
            if (a.move < 0) continue;
            ++p.done;
            p.first_undone = static_cast<size_t>(a.move) + 1;
            if (options_.on_move) options_.on_move(a.move, MoveEvent::kDone);
            const machine::Move& mv = job.moves[static_cast<size_t>(a.move)];
            if (mv.kind == machine::MoveKind::kDraw)
              p.drawn_mm += lengths[static_cast<size_t>(a.move)];
            p.stroke = mv.stroke;
            if (have_times) done_est += options_.move_time_s[static_cast<size_t>(a.move)];
          }
          // The firmware's queue is empty, yet the job has moves it has not been given: a stall.
          if (phase == Phase::kStreaming && accepted.empty() &&
              (next < job.moves.size() || unacked > 0)) {
            ++p.underruns;
          }
          report();
          break;
        }
        case Message::Kind::kErr: {
          Pending pd{Sent::kImmediate, -1, ""};
          if (!pending_.empty()) {
            pd = pending_.front();
            pending_.pop_front();
          }
          if (pd.what == Sent::kMove || pd.what == Sent::kHome) --unacked;
          std::ostringstream why;
          why << "the machine refused '" << trimmed(pd.line) << "': " << line;
          if (pd.what == Sent::kMove) {
            why << " (move " << pd.move + 1 << " of " << p.total << ", stroke "
                << job.moves[static_cast<size_t>(pd.move)].stroke << ")";
          }
          if (phase == Phase::kStreaming) {
            begin_stop(StreamResult::Outcome::kRefused, why.str());
          } else if (pd.what == Sent::kStop || pd.what == Sent::kLift) {
            result.message += "; and stopping failed: " + why.str();
            phase = Phase::kFinished;
          }
          break;
        }
        case Message::Kind::kAlarm:
          result.outcome = StreamResult::Outcome::kAlarm;
          result.message = "the machine raised an alarm: " + line +
                           " (all motion stopped; it needs HOME before anything else)";
          phase = Phase::kFinished;
          break;
        case Message::Kind::kReady:
          // Its position is lost: any move now, even a pen lift, would go to the wrong place.
          result.outcome = StreamResult::Outcome::kReset;
          result.message = "the machine restarted in the middle of the job (" + line +
                           "): its position is lost and the pen may be down; nothing more was "
                           "sent. It needs HOME before anything else. First move not completed: " +
                           first_undone_text(job, p.first_undone);
          phase = Phase::kFinished;
          break;
        default:
          break;  // STATUS lines and anything else carry no reply of their own
      }
    }
  } catch (const LinkError& e) {
    // The port is gone or the machine went silent: nothing can be sent, not even a pen lift.
    result.outcome = StreamResult::Outcome::kLinkLost;
    result.message = std::string("the link to the machine was lost: ") + e.what() +
                     ". First move not completed: " + first_undone_text(job, p.first_undone);
  }
  report();
  pending_.clear();
  return result;
}

}  // namespace penscript::link
