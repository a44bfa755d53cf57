// Streamer::run: one job on the link. Every queued command goes out as a numbered line; the
// firmware runs a number only when it is the one it expects next, so each line runs at most once
// and in order whatever the wire does to it. This side has to make sure every line gets there:
//  - an ERR with RESEND:<n>, a line refused as damaged, or a line unanswered for ack_timeout_s
//    starts a resync: a line end (to finish a line that lost its own), two probes "N0 STATUS"
//    (never a valid number: always answered ERR 14 RESEND:<expected>) and a plain STATUS as a
//    fence. Replies before the fence's are the old window's and are not acted on; at the fence the
//    streamer goes back to the number both probes gave and sends on from there.
//  - replies carry no checksum, so only a reply exactly as the firmware prints it counts
//    (Message::exact), an OK's ID must be a line in flight and a DONE's an accepted one, and a
//    DONE that skips ahead is believed only once a later one agrees (or STATUS says IDLE).
// Typed commands and the control lines (STATUS probes, PAUSE, RESUME, STOP and the pen lift after
// it) stay plain: they take no line number, so they can never be confused with a job's line.
#include <algorithm>
#include <sstream>

#include "line_log.h"
#include "streamer.h"

namespace penscript::link {

namespace {

// "move 41 of 230 (stroke 3)", or "none (all 230 moves were done)": where a stopped job stands.
std::string first_undone_text(const machine::Job& job, size_t index) {
  const size_t total = job.moves.size();
  if (index >= total) return "none (all " + std::to_string(total) + " moves were done)";
  return "move " + std::to_string(index + 1) + " of " + std::to_string(total) + " (stroke " +
         std::to_string(job.moves[index].stroke) + ")";
}

std::string without_newline(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// Refusals that say the line came damaged, not that the command is wrong: find where numbering
// stands and send on. The streamer only makes well-formed lines, so a parse error (codes 1-8, 15)
// means a line was damaged on the way (a numbered line's damage is refused by its CRC first, so
// this is a plain control line's), and a full queue (9) follows a damaged FREE. Only "not homed",
// "out of range" and "alarm" are about the command itself.
bool transient(long code) {
  return code != 10 && code != 11 && code != 12;
}

}  // namespace

class Streamer::Run {
 public:
  Run(Streamer& s, const machine::Job& job, const ProgressFn& progress,
      const std::atomic<bool>* cancel)
      : s_(s),
        link_(s.link_),
        o_(s.options_),
        job_(job),
        progress_(progress),
        cancel_(cancel),
        p_(result_.progress),
        lengths_(machine::move_lengths_mm(job)) {
    p_.total = job.moves.size();
    for (size_t i = 0; i < job.moves.size(); ++i) {
      if (job.moves[i].kind == machine::MoveKind::kDraw) p_.total_draw_mm += lengths_[i];
    }
    have_times_ = o_.move_time_s.size() == job.moves.size();
    if (have_times_) {
      for (double t : o_.move_time_s) total_est_ += t;
    }
    free_ = s.info_.capacity > 0 ? s.info_.capacity : 1;
  }

  StreamResult go() {
    t0_ = link_.now_s();
    last_heard_ = t0_;
    try {
      start_resync();  // where numbering stands: this job's first line gets the number expected
      while (phase_ != Phase::kFinished) turn();
      if (confirmed_) swallow_trailing_ok();
    } catch (const LinkError& e) {
      // The port is gone or the machine went silent: nothing can be sent, not even a pen lift.
      finish(StreamResult::Outcome::kLinkLost,
             std::string("the link to the machine was lost: ") + e.what() + ".");
    }
    report();
    return result_;
  }

 private:
  enum class Phase { kStreaming, kStopping, kLifting, kFinished };
  using Outcome = StreamResult::Outcome;

  void turn() {
    if (phase_ == Phase::kStreaming && cancel_ && cancel_->load()) {
      begin_stop(Outcome::kCancelled, "stopped by the user");
    }
    if (phase_ == Phase::kStreaming && !resyncing_) {
      if (s_.pause_wanted_.load() != paused_sent_) {
        paused_sent_ = !paused_sent_;
        link_.write(paused_sent_ ? "PAUSE\n" : "RESUME\n");
      }
      fill();
      if (all_logged() && accepted_ == log_.end() - 1 && done_ == accepted_ && !confirm_sent_) {
        // Every DONE came: a STATUS saying IDLE confirms it (a DONE could have come damaged).
        link_.write("STATUS\n");
        confirm_sent_ = true;
        confirm_at_ = link_.now_s();
      }
    }
    std::string line;
    if (!s_.next_line(0.25, line)) {
      on_silence();
      return;
    }
    last_heard_ = link_.now_s();
    probe_at_ = -1;  // anything heard means it is alive
    on_line(line);
  }

  // The confirming STATUS's own OK, so that the next command does not take it for its reply.
  void swallow_trailing_ok() {
    std::string line;
    if (!s_.next_line(o_.ack_timeout_s, line)) return;
    const Message m = parse_message(line);
    if (m.kind != Message::Kind::kOk || m.id >= 0) s_.buffer_.insert(0, line + "\n");
  }

  bool all_logged() const {
    return next_move_ == job_.moves.size() && (!o_.home || home_logged_) &&
           (!o_.home_check || check_line_ > 0);
  }

  // Sends lines (new, or again after a resync) while the firmware's queue has room for them.
  void fill() {
    bool sent_any = false;
    while (send_pos_ - 1 - accepted_ < free_) {
      if (send_pos_ == log_.end()) {
        if (o_.home && !home_logged_) {
          log_.add(LineLog::Kind::kHome, -1);
          home_logged_ = true;
          machine_homed_ = false;  // homing clears HOMED until it ends
        } else if (next_move_ < job_.moves.size()) {
          log_.add(LineLog::Kind::kMove, static_cast<long>(next_move_++));
        } else if (o_.home_check && check_line_ < 0) {
          check_line_ = log_.add(LineLog::Kind::kHome, -1);
          machine_homed_ = false;  // HOMED:0 while it runs is this HOME, not a reset
        } else {
          break;
        }
      }
      result_.max_lines_kept = std::max(result_.max_lines_kept, log_.size());
      transmit(send_pos_++);
      sent_any = true;
    }
    if (sent_any) report();
  }

  void transmit(long number) {
    const LineLog::Entry& e = log_.at(number);
    const std::string command =
        e.kind == LineLog::Kind::kHome
            ? "HOME"
            : without_newline(move_line(job_.moves[static_cast<size_t>(e.move)]));
    link_.write(numbered_line(number, command));
    if (number <= sent_high_) {
      ++result_.resends;
    } else {
      sent_high_ = number;
      if (e.kind == LineLog::Kind::kMove) {
        ++p_.sent;
        if (o_.on_move) o_.on_move(e.move, MoveEvent::kSent);
      }
    }
    if (ack_since_ < 0) ack_since_ = link_.now_s();
    result_.max_in_flight = std::max(result_.max_in_flight, static_cast<size_t>(number - done_));
  }

  void on_line(const std::string& line) {
    const Message m = parse_message(line);
    // The two heads no other message can turn into: believed even when the rest is damaged.
    if (m.kind == Message::Kind::kReady) {
      // Its position is lost: any move now, even a pen lift, would go to the wrong place.
      return finish(Outcome::kReset,
                    "the machine restarted in the middle of the job (" + line +
                        "): its position is lost and the pen may be down; nothing more was sent. "
                        "It needs HOME before anything else.");
    }
    if (m.kind == Message::Kind::kAlarm) {
      return finish(Outcome::kAlarm, "the machine raised an alarm: " + line +
                                         " (all motion stopped; it needs HOME before anything "
                                         "else).");
    }
    if (!m.exact) {
      ++result_.garbled;
      swallow_ok_ = false;
      // A damaged ERR was most likely a RESEND: no need to wait for the timeout.
      if (line.rfind("ERR", 0) == 0 && phase_ == Phase::kStreaming && !resyncing_) start_resync();
      return;
    }
    if (resyncing_) silent_rounds_ = 0;  // it is talking
    if (swallow_ok_) {
      swallow_ok_ = false;
      if (m.kind == Message::Kind::kOk && m.id < 0) return;  // the fence's own OK
    }
    switch (m.kind) {
      case Message::Kind::kOk:
        return on_ok(m);
      case Message::Kind::kDone:
        return on_done(m);
      case Message::Kind::kStatus:
        return on_status(m);
      case Message::Kind::kErr:
        return on_err(m, line);
      case Message::Kind::kDrift:
        if (m.id == check_line_ && m.id > done_) {
          result_.home_check.reported = true;
          result_.home_check.drift[0] = m.x;
          result_.home_check.drift[1] = m.y;
          result_.home_check.drift[2] = m.z;
        }
        return;
      default:
        return;
    }
  }

  void on_ok(const Message& m) {
    if (phase_ == Phase::kLifting) {
      if (m.id >= 0 && lift_id_ < 0) lift_id_ = m.id;  // everything older came before STOP's OK
      return;
    }
    if (m.id >= 0) {
      if (m.id > accepted_ && m.id < send_pos_) {  // else a repeated answer or a damaged ID
        accept_to(m.id);
        if (!resyncing_) free_ = m.free;
      }
      return;
    }
    // A plain line's OK: STOP's (the firmware sends it at rest), or a probe's or PAUSE's.
    if (resyncing_ && resend_seen_.size() >= 2) return end_resync(nullptr, m.free);
    if (phase_ == Phase::kStopping) {
      if (o_.home && !homed_) {
        // Stopped while homing, which lifts the pen first: this job never lowered it, and the
        // firmware takes no MOVE until it is homed again.
        result_.message += " (during homing: the pen was never lowered; HOME again first)";
        phase_ = Phase::kFinished;
        return;
      }
      if (check_line_ > 0 && accepted_ >= check_line_ && done_ >= check_line_ - 1) {
        // Stopped during the closing home check: every move had run, the homing lifted the pen
        // first (Z homes before X and Y), and a MOVE would be refused until a HOME succeeds.
        result_.message +=
            " (during the home check after the last move: the pen is up; HOME "
            "again first)";
        phase_ = Phase::kFinished;
        return;
      }
      link_.write(lift_line(o_.pen_up_z));
      phase_ = Phase::kLifting;
    } else if (phase_ == Phase::kStreaming && !resyncing_) {
      free_ = m.free;
    }
  }

  void on_done(const Message& m) {
    if (phase_ == Phase::kLifting) {
      if (lift_id_ >= 0 && m.id >= lift_id_) {
        result_.pen_lifted = true;
        phase_ = Phase::kFinished;
      }
      return;
    }
    if (m.id <= done_ || m.id > accepted_) return;  // old news, or damaged
    if (phase_ == Phase::kStreaming && !resyncing_) free_ = m.free;
    if (tentative_ > done_ && m.id > tentative_) finish_to(tentative_);  // a later one agrees
    if (m.id == done_ + 1) {
      finish_to(m.id);
      tentative_ = -1;
    } else {
      tentative_ = m.id;  // a DONE was lost, or this one is damaged: wait for the next
    }
    // The firmware's queue is empty, yet the job has lines it has not been given: a stall.
    if (phase_ == Phase::kStreaming && done_ == accepted_ &&
        (!all_logged() || send_pos_ - 1 > accepted_)) {
      ++p_.underruns;
    }
    report();
  }

  void on_status(const Message& m) {
    if (resyncing_) return end_resync(&m, m.free);
    if (phase_ == Phase::kStreaming) free_ = m.free;  // with every DONE lost, only this tells
    machine_state(m);
  }

  // What a STATUS says about the job, whether it answered a probe or a resync's fence.
  void machine_state(const Message& m) {
    if (m.state == "ALARM") {
      return finish(Outcome::kAlarm,
                    "the machine is in ALARM (its ALARM message came damaged): all motion "
                    "stopped; it needs HOME before anything else.");
    }
    if (machine_homed_ && !m.homed && !unhomed_once_) {
      // Replies carry no checksum, and one flipped bit turns HOMED:1 into HOMED:0: ask again
      // before calling it a reset. A reset firmware refuses every numbered line meanwhile (its
      // numbering starts at 1 again), so nothing runs while the answer is awaited.
      unhomed_once_ = true;
      link_.write("STATUS\n");
      return;
    }
    if (m.homed) unhomed_once_ = false;
    if (machine_homed_ && !m.homed) {
      return finish(Outcome::kReset,
                    "the machine says it is not homed any more (it restarted, and its banner "
                    "came damaged): its position is lost; nothing more was sent. It needs HOME "
                    "before anything else.");
    }
    if (m.state == "IDLE") {
      finish_to(accepted_);  // at rest with an empty queue: all it accepted has run
      tentative_ = -1;
      if (confirm_sent_ && all_logged() && accepted_ == log_.end() - 1 &&
          phase_ == Phase::kStreaming) {
        phase_ = Phase::kFinished;
        confirmed_ = true;
      }
    } else {
      confirm_sent_ = false;  // still running: ask again after the next DONE or timeout
    }
  }

  void on_err(const Message& m, const std::string& line) {
    const long code = std::strtol(m.code.c_str(), nullptr, 10);
    if (phase_ == Phase::kStopping || phase_ == Phase::kLifting) {
      if (m.resend >= 0 || code == 14 || code == 13) return;  // a job line's late answer
      result_.message += "; and stopping failed: " + line;
      phase_ = Phase::kFinished;
      return;
    }
    if (resyncing_) {
      if (m.resend >= 0) resend_seen_.push_back(m.resend);
      return;
    }
    if (m.resend >= 0 || transient(code)) {
      start_resync();
      if (m.resend >= 0) resend_seen_.push_back(m.resend);
      return;
    }
    if (code == 12) {
      return finish(Outcome::kAlarm,
                    "the machine is in ALARM (" + line +
                        "; its ALARM message came damaged): it needs HOME before anything else.");
    }
    // A real refusal: the oldest line not accepted is the one refused.
    std::ostringstream why;
    const long number = accepted_ + 1;
    if (log_.has(number)) {
      const LineLog::Entry& e = log_.at(number);
      if (e.kind == LineLog::Kind::kMove) {
        const size_t i = static_cast<size_t>(e.move);
        why << "the machine refused '" << without_newline(move_line(job_.moves[i])) << "': " << line
            << " (move " << i + 1 << " of " << p_.total << ", stroke " << job_.moves[i].stroke
            << ")";
      } else {
        why << "the machine refused 'HOME': " << line;
      }
    } else {
      why << "the machine refused a line: " << line;
    }
    begin_stop(Outcome::kRefused, why.str());
  }

  void on_silence() {
    const double now = link_.now_s();
    if (resyncing_) {
      if (now - resync_at_ > o_.resync_timeout_s) start_resync();
      return;
    }
    if (phase_ == Phase::kStreaming && ack_since_ >= 0 && send_pos_ - 1 > accepted_ &&
        now - ack_since_ > o_.ack_timeout_s) {
      return start_resync();  // a line or its OK was lost, or a line never ended
    }
    if (phase_ == Phase::kStreaming && confirm_sent_ && now - confirm_at_ > o_.ack_timeout_s) {
      confirm_sent_ = false;  // the confirming STATUS or its answer was lost: ask again
    }
    if (phase_ == Phase::kStreaming && probe_at_ < 0 && now - last_heard_ > o_.quiet_probe_s) {
      link_.write("STATUS\n");  // nothing heard for long: is it alive? (a lost DONE, too)
      probe_at_ = now;
    } else if (probe_at_ >= 0 && now - probe_at_ > o_.reply_timeout_s) {
      throw LinkError("the machine stopped answering (no reply to STATUS for " +
                      std::to_string(static_cast<int>(o_.reply_timeout_s)) + " s)");
    }
    if (phase_ != Phase::kStreaming && now > stop_deadline_) {
      throw LinkError("the machine did not confirm stopping and lifting the pen");
    }
  }

  void start_resync() {
    if (synced_ && !resyncing_) ++result_.resyncs;
    // A noisy line makes many rounds fail, and that is fine; giving up is for a machine that says
    // nothing intelligible at all, or never a RESEND (a firmware without the integrity layer).
    if (++silent_rounds_ > o_.max_resyncs) {
      throw LinkError(
          "the machine stopped answering while the streamer asked where line "
          "numbering stands (" +
          std::to_string(o_.max_resyncs) + " tries)");
    }
    resyncing_ = true;
    resend_seen_.clear();
    resync_at_ = link_.now_s();
    // Three probes: any two answers in a row that agree will do.
    const std::string probe = numbered_line(0, "STATUS");
    link_.write("\n" + probe + probe + probe + "STATUS\n");
  }

  // The fence came: its STATUS, or (when that came damaged) the OK after it.
  void end_resync(const Message* status, long free) {
    resyncing_ = false;
    swallow_ok_ = status != nullptr;
    // The last two answers before the fence are probes': they must agree (an older one may be
    // from before lines in flight were accepted, and one number alone may be damaged).
    const size_t n = resend_seen_.size();
    if (n < 2 || resend_seen_[n - 1] != resend_seen_[n - 2]) {
      if (++no_resend_rounds_ > o_.max_resyncs) {
        throw LinkError("the machine did not tell where line numbering stands after " +
                        std::to_string(o_.max_resyncs) +
                        " tries (no RESEND to N0 STATUS: does its firmware have the integrity "
                        "layer of docs/protocol.md?)");
      }
      return start_resync();
    }
    no_resend_rounds_ = 0;
    const long e = resend_seen_.back();
    if (!synced_) {
      log_.reset(e);
      accepted_ = told_ = done_ = sent_high_ = e - 1;
      send_pos_ = e;
      synced_ = true;
      machine_homed_ = status && status->homed;
    } else {
      if (e < log_.first()) {
        // It wants a line it has already run: its numbering started again, or both RESENDs lost
        // the same digit on the way. A reset also clears HOMED: a fence saying HOMED:1 means
        // damage, so ask again.
        if (!status || status->homed) return start_resync();
        return finish(Outcome::kReset,
                      "the machine's line numbering started again at " + std::to_string(e) +
                          " (it restarted, and its banner came damaged): its position is lost; "
                          "nothing more was sent. It needs HOME before anything else.");
      }
      if (e > send_pos_) return start_resync();  // a line never sent: a damaged number
      if (e - 1 > accepted_) {
        accept_to(e - 1);
      } else {
        accepted_ = e - 1;  // an OK's ID came damaged upwards: send from where it really is
      }
      send_pos_ = e;
    }
    free_ = free;
    ack_since_ = -1;
    confirm_sent_ = false;
    if (!status) return;
    paused_sent_ = status->state == "PAUSED";  // the turn sends PAUSE or RESUME if that is wrong
    machine_state(*status);
  }

  void accept_to(long number) {
    for (long n = told_ + 1; n <= number; ++n) {
      const LineLog::Entry& e = log_.at(n);
      if (e.kind == LineLog::Kind::kMove && o_.on_move) o_.on_move(e.move, MoveEvent::kAccepted);
    }
    told_ = std::max(told_, number);
    accepted_ = number;
    ack_since_ = send_pos_ - 1 > accepted_ ? link_.now_s() : -1;
  }

  void finish_to(long number) {
    for (long n = done_ + 1; n <= number; ++n) {
      const LineLog::Entry e = log_.at(n);
      if (e.kind == LineLog::Kind::kHome) {
        homed_ = machine_homed_ = true;
        continue;
      }
      const size_t i = static_cast<size_t>(e.move);
      ++p_.done;
      p_.first_undone = i + 1;
      const machine::Move& mv = job_.moves[i];
      if (mv.kind == machine::MoveKind::kDraw) p_.drawn_mm += lengths_[i];
      p_.stroke = mv.stroke;
      if (have_times_) done_est_ += o_.move_time_s[i];
      if (o_.on_move) o_.on_move(e.move, MoveEvent::kDone);
    }
    if (number > done_) done_ = number;
    log_.drop_before(done_ + 1);  // finished lines are never asked for again
  }

  void begin_stop(Outcome outcome, const std::string& why) {
    result_.outcome = outcome;
    result_.message = why;
    link_.write("STOP\n");
    phase_ = Phase::kStopping;
    resyncing_ = false;
    stop_deadline_ = link_.now_s() + o_.stop_timeout_s;
  }

  // Ends the job without a stop (nothing can or may be sent): says where it stands.
  void finish(Outcome outcome, const std::string& why) {
    result_.outcome = outcome;
    result_.message =
        why + " First move not completed: " + first_undone_text(job_, p_.first_undone);
    phase_ = Phase::kFinished;
  }

  void report() {
    p_.elapsed_s = link_.now_s() - t0_;
    if (have_times_) {
      // The estimate is a rest-to-rest bound; once a part is done, scale it by how it went.
      const double pace =
          done_est_ > 0.02 * total_est_ && p_.elapsed_s > 1 ? p_.elapsed_s / done_est_ : 1;
      p_.remaining_s = std::max(0.0, (total_est_ - done_est_) * pace);
    }
    if (progress_) progress_(p_);
  }

  Streamer& s_;
  Transport& link_;
  const StreamOptions& o_;
  const machine::Job& job_;
  const ProgressFn& progress_;
  const std::atomic<bool>* cancel_;
  StreamResult result_;
  Progress& p_;
  std::vector<double> lengths_;
  bool have_times_ = false;
  double total_est_ = 0, done_est_ = 0, t0_ = 0;

  Phase phase_ = Phase::kStreaming;
  LineLog log_;
  bool synced_ = false;   // the first resync told this job's first number
  long accepted_ = 0;     // the newest line the firmware has accepted
  long told_ = 0;         // the newest reported kAccepted (accepted_ may go back, never this)
  long done_ = 0;         // the newest line finished
  long tentative_ = -1;   // a DONE that skipped ahead, not believed yet
  long send_pos_ = 1;     // the next line to send
  long sent_high_ = 0;    // the newest line ever sent
  size_t next_move_ = 0;  // the next move of the job to give a number
  bool home_logged_ = false;
  long check_line_ = -1;        // the end-of-job home check's line number, once it has one
  bool homed_ = false;          // this job's HOME has finished
  bool machine_homed_ = false;  // the machine is homed, as far as this job knows
  long free_ = 1;
  bool paused_sent_ = false;

  bool resyncing_ = false;
  double resync_at_ = 0;
  int silent_rounds_ = 0;     // resyncs in a row with nothing intelligible heard
  int no_resend_rounds_ = 0;  // fences in a row without two agreeing RESENDs
  std::vector<long> resend_seen_;
  bool swallow_ok_ = false;
  bool unhomed_once_ = false;  // a STATUS said HOMED:0 on a homed machine; a second one is a reset

  double ack_since_ = -1;  // when the oldest unanswered line went out, -1 when none waits
  double last_heard_ = 0, probe_at_ = -1;
  bool confirm_sent_ = false, confirmed_ = false;
  double confirm_at_ = 0;
  double stop_deadline_ = 0;
  long lift_id_ = -1;
};

StreamResult Streamer::run(const machine::Job& job, const ProgressFn& progress,
                           const std::atomic<bool>* cancel) {
  check_limits(job);
  Run run(*this, job, progress, cancel);
  StreamResult r = run.go();
  pending_.clear();
  return r;
}

}  // namespace penscript::link
