// Streamer::run: one job on the link. Every queued command goes out as a numbered line; the
// firmware runs a number only when it is the one it expects next, so each line runs at most once
// and in order whatever the wire does to it. This side has to make sure every line gets there:
//  - an ERR with RESEND:<n> for a line it has sent sends again from n at once (go-back-N); the
//    refusals of the lines sent behind it are old news and ignored (the streamer counts the
//    answers still due: each line gets one). Each such loss halves the window of lines sent ahead
//    of their answers, and each line accepted widens it again (as TCP's congestion window): on a
//    noisy line every lost line costs the lines behind it.
//  - when every answer due has come and lines are still unanswered (their answers came damaged),
//    it sends again from the oldest at once; it does not wait for a timeout.
//  - a line unanswered for the reply timeout (the measured round trip, as TCP's:
//    rtt_estimator.h), a RESEND below the oldest line kept, or a refusal without one starts a
//    resync: a line end (to finish a line that lost its own), three probes "N0 STATUS" (never a
//    valid number: always answered ERR 14 RESEND:<expected>; eight after a round that failed) and
//    a plain STATUS as a fence. Replies before the fence's are the old window's and are not acted
//    on; at the fence the streamer goes back to the number two answers agreed on.
//  - the firmware is kept fed meanwhile: right behind each round's fence go the few lines it most
//    likely wants next, so they run a round trip sooner when the guess was right; when it was
//    wrong, the firmware refuses them (it runs a number only when it is the one it expects) and
//    the streamer knows their refusals are stale.
//  - replies carry no checksum, so only a reply exactly as the firmware prints it counts
//    (Message::exact), an OK's ID must be a line in flight and a DONE's an accepted one, and a
//    DONE that skips ahead is believed only once a later one agrees (or STATUS says IDLE).
// Typed commands and the control lines (STATUS probes, PAUSE, RESUME, STOP and the pen lift after
// it) stay plain: they take no line number, so they can never be confused with a job's line.
#include <algorithm>
#include <deque>
#include <sstream>
#include <utility>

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

size_t count_of(const std::string& line, const char* what) {
  size_t n = 0;
  for (size_t at = line.find(what); at != std::string::npos; at = line.find(what, at + 1)) ++n;
  return n;
}

// How many final replies (an OK or an ERR) a damaged line most likely was: none when it kept
// letters of a DONE, a STATUS or a DRIFT; more than one when a lost line end merged replies.
long final_replies_in(const std::string& line) {
  for (const char* other : {"DON", "ONE", "STAT", "ATUS", "IDLE", "MOVING", "HOMED", "DRIFT"}) {
    if (line.find(other) != std::string::npos) return 0;
  }
  return static_cast<long>(std::max<size_t>(1, count_of(line, "ERR") + count_of(line, "OK")));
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
    capacity_ = free_;
    window_ = static_cast<double>(capacity_);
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
    result_.reply_timeout_s = s_.rtt_.timeout_s();
    report();
    return result_;
  }

 private:
  enum class Phase { kStreaming, kStopping, kLifting, kFinished };
  using Outcome = StreamResult::Outcome;

  void turn() {
    const double rto = s_.rtt_.timeout_s();
    if (phase_ == Phase::kStreaming && cancel_ && cancel_->load()) {
      begin_stop(Outcome::kCancelled, "stopped by the user");
    }
    if (phase_ == Phase::kStreaming && !resyncing_) {
      if (s_.pause_wanted_.load() != paused_sent_) {
        paused_sent_ = !paused_sent_;
        send(paused_sent_ ? "PAUSE\n" : "RESUME\n");
        control_sent_ = true;  // until its OK: a refusal may be its, and only a resync tells
      }
      fill();
      if (all_logged() && accepted_ == log_.end() - 1 && done_ == accepted_ && !confirm_sent_) {
        // Every DONE came: a STATUS saying IDLE confirms it (a DONE could have come damaged).
        send("STATUS\n");
        confirm_sent_ = true;
        confirm_at_ = link_.now_s();
      }
    }
    std::string line;
    if (!s_.next_line(wait_s(rto), line)) {
      on_partial(rto);
      on_silence(rto);
      return;
    }
    last_heard_ = link_.now_s();
    probe_at_ = -1;  // anything heard means it is alive
    on_line(line);
  }

  // How long the turn may wait for a reply: until the next timer is due (a reply timeout of a few
  // milliseconds must not wait out a quarter of a second), at most 0.25 s.
  double wait_s(double rto) const {
    const double now = link_.now_s();
    double wait = 0.25;
    auto until = [&](double t) { wait = std::min(wait, std::max(0.001, t - now)); };
    if (resyncing_) until(resync_at_ + std::min(rto, o_.resync_timeout_s));
    if (!resyncing_ && ack_since_ >= 0 && send_pos_ - 1 > accepted_) until(ack_since_ + rto);
    if (confirm_sent_) until(confirm_at_ + rto);
    if (partial_since_ >= 0) until(partial_since_ + rto);
    return wait;
  }

  // Bytes of a reply without its line end for the reply timeout: the line end was lost, and the
  // reply waits for the next one to come (as its damaged head). When nothing else is due to come
  // (the last DONE of a job), a STATUS makes it come, rather than the quiet probe's long wait.
  void on_partial(double rto) {
    if (s_.buffer_.empty()) {
      partial_since_ = -1;
      return;
    }
    const double now = link_.now_s();
    if (partial_since_ < 0) partial_since_ = now;
    if (now - partial_since_ <= rto || phase_ != Phase::kStreaming || resyncing_) return;
    partial_since_ = now;
    if (send_pos_ - 1 > accepted_) return;  // the ack timeout sees to lines in flight
    ++result_.garbled_probes;
    send("STATUS\n");
    confirm_sent_ = all_logged() && accepted_ == log_.end() - 1;
    confirm_at_ = now;
  }

  // The confirming STATUS's own OK, so that the next command does not take it for its reply.
  void swallow_trailing_ok() {
    std::string line;
    if (!s_.next_line(s_.rtt_.timeout_s(), line)) return;
    const Message m = parse_message(line);
    if (m.kind != Message::Kind::kOk || m.id >= 0) s_.buffer_.insert(0, line + "\n");
  }

  // Writes lines that get `replies` final replies (an OK or an ERR) between them: what is still
  // due tells a damaged reply that was the last one due from one with more behind it.
  void send(const std::string& bytes, long replies = 1) {
    link_.write(bytes);
    answers_due_ += replies;
  }

  // `n` final replies came (exact, or damaged but most likely OKs or ERRs).
  void answered(long n = 1) {
    answers_due_ = std::max(0L, answers_due_ - n);
    old_answers_ = std::max(0L, old_answers_ - n);
  }

  // Every reply due has come, and lines are still unanswered: their answers came damaged, or
  // the lines were lost. Their answer is not coming: send again from the oldest not accepted,
  // now (the firmware answers it with its OK again, or with the RESEND that says where it is).
  void all_answered() {
    if (answers_due_ > 0 || phase_ != Phase::kStreaming) return;
    if (resyncing_) return round_answered();
    if (!synced_ || send_pos_ - 1 <= accepted_) return;
    ++result_.garbled_probes;
    go_back(accepted_ + 1);
  }

  // Every answer of a resync's round came and none was the fence (it came damaged, or its
  // STATUS did and was refused): take what the probes said, or ask again now.
  void round_answered() {
    ++result_.garbled_probes;
    if (agreed_resend() >= 0) return end_resync(nullptr, free_);
    start_resync();
  }

  // Sends again from `number` (which the firmware asked for, or the oldest not accepted): the
  // answers still due are to lines sent before, and their RESENDs are old news. A line lost or
  // damaged halves the window of lines sent ahead of their answers (as TCP's congestion window):
  // on a noisy line each lost line costs the lines behind it, which the firmware refuses.
  void go_back(long number) {
    ++result_.go_backs;
    // At most the lines after `number` sent so far are still to answer (what is due may be
    // overcounted: a merged reply that kept no letters is counted as none).
    old_answers_ = std::min(answers_due_, std::max(0L, sent_high_ - number));
    send_pos_ = number;
    ack_since_ = -1;  // the reply timeout runs from the line sent again
    window_ = std::max(kMinWindow, window_ / 2);
  }

  bool all_logged() const {
    return next_move_ == job_.moves.size() && (!o_.home || home_logged_) &&
           (!o_.home_check || check_line_ > 0);
  }

  // Sends lines (new, or again after a resync) while the firmware's queue has room for them.
  void fill() {
    bool sent_any = false;
    // The queue holds at most the lines sent and not finished (none when every line accepted has
    // finished): a FREE below that is stale or lost a digit on the way (FREE:30 read as FREE:0
    // would stall the job until the quiet probe). The lines sent and not accepted are counted
    // against it below, so this never overfills the queue.
    const long free =
        done_ == accepted_ ? capacity_ : std::max(free_, capacity_ - (sent_high_ - done_));
    while (send_pos_ - 1 - accepted_ < std::min(free, static_cast<long>(window_))) {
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
    send(numbered_line(number, command));
    if (number <= sent_high_) {
      ++result_.resends;
      // Karn's rule: an answer to a line sent twice may be to either copy, and the lines after it
      // are answered only once it is: none of them times a round trip.
      while (!first_sent_.empty() && first_sent_.back().first >= number) first_sent_.pop_back();
    } else {
      sent_high_ = number;
      first_sent_.push_back({number, link_.now_s()});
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
    if (!m.exact) return on_garbled(line);
    if (resyncing_) silent_rounds_ = 0;  // it is talking
    if (swallow_ok_) {
      swallow_ok_ = false;
      if (m.kind == Message::Kind::kOk && m.id < 0) return answered();  // the fence's own OK
    }
    const bool old = old_answers_ > 0;  // an answer to a line sent before the last go-back
    if (m.kind == Message::Kind::kOk || m.kind == Message::Kind::kErr) answered();
    switch (m.kind) {
      case Message::Kind::kOk:
        on_ok(m);
        return all_answered();
      case Message::Kind::kDone:
        return on_done(m);
      case Message::Kind::kStatus:
        return on_status(m);
      case Message::Kind::kErr:
        on_err(m, line, old);
        return all_answered();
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

  // A reply that is not exactly a firmware message. It may have been the answer a timer waits for
  // (an OK, a RESEND, a STATUS): ask at once rather than wait the timeout out.
  void on_garbled(const std::string& line) {
    ++result_.garbled;
    swallow_ok_ = false;
    const long finals = final_replies_in(line);
    const bool final_reply = finals > 0;
    if (final_reply) {
      answered(finals);
      all_answered();
    }
    if (phase_ != Phase::kStreaming || resyncing_) return;
    // A damaged DONE needs nothing: the next DONE, or the STATUS at the end, says as much.
    if (send_pos_ - 1 > accepted_) return;  // lines await answers: all_answered() sees to them
    if (confirm_sent_ || (all_logged() && accepted_ == log_.end() - 1)) {
      // Maybe the end-of-job STATUS's answer, or one of the last DONEs: ask again now.
      ++result_.garbled_probes;
      confirm_now();
    }
  }

  // The STATUS that ends a job: IDLE says every line accepted has run.
  void confirm_now() {
    send("STATUS\n");
    confirm_sent_ = true;
    confirm_at_ = link_.now_s();
  }

  void on_ok(const Message& m) {
    if (phase_ == Phase::kLifting) {
      if (m.id >= 0 && lift_id_ < 0) lift_id_ = m.id;  // everything older came before STOP's OK
      return;
    }
    if (m.id >= 0) {
      if (m.id >= stale_resend_ - 1) stale_left_ = 0;  // past the speculative lines' refusals
      if (m.id == sent_high_ && !resyncing_) answers_due_ = old_answers_ = 0;  // the last due
      // Any line ever sent: a go-back may have been for a damaged or old RESEND.
      if (m.id > accepted_ && m.id <= sent_high_) {  // else a repeated answer or a damaged ID
        sample_round_trip(m.id);
        accept_to(m.id);
        if (!resyncing_) free_ = m.free;
      }
      return;
    }
    // A plain line's OK: STOP's (the firmware sends it at rest), or a probe's or PAUSE's.
    control_sent_ = false;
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
      send(lift_line(o_.pen_up_z));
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
    // How often DONEs come (a smoothed interval): their silence for much longer says one was lost.
    const double now = link_.now_s();
    if (last_done_at_ > 0) {
      const double gap = now - last_done_at_;
      done_gap_s_ = done_gap_s_ > 0 ? 0.875 * done_gap_s_ + 0.125 * gap : gap;
    }
    last_done_at_ = now;
    if (phase_ == Phase::kStreaming && !resyncing_) free_ = m.free;
    if (tentative_ > done_ && m.id > tentative_) finish_to(tentative_);  // a later one agrees
    if (m.id == done_ + 1) {
      finish_to(m.id);
      tentative_ = -1;
    } else {
      tentative_ = m.id;  // a DONE was lost, or this one is damaged: wait for the next
      // No next one comes after the job's last: STATUS says whether all has run.
      if (phase_ == Phase::kStreaming && all_logged() && m.id == log_.end() - 1 && !confirm_sent_)
        confirm_now();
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
      send("STATUS\n");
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

  void on_err(const Message& m, const std::string& line, bool old) {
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
    if (m.resend >= 0 && m.resend == stale_resend_ && stale_left_ > 0) {
      --stale_left_;  // a speculative line's refusal, from before the line it wants went again
      return;
    }
    if (m.resend >= 0 && old) return;  // from before the lines it wants went again
    if (m.resend >= log_.first() && m.resend <= accepted_) return;  // it has taken that since
    if (m.resend > accepted_ && m.resend <= sent_high_) {
      // It refused a line (damaged, or after a lost one) and says which it wants: send from
      // there at once; the refusals behind this one are old news.
      return go_back(m.resend);
    }
    if (m.resend > sent_high_) return;  // nothing sent is missing: a damaged number, or a copy
    if (m.resend < 0 && transient(code) && send_pos_ - 1 > accepted_ && !control_sent_) {
      // A numbered line damaged where its number was: refused, the RESENDs of the lines behind
      // it (or all_answered(), when it was the last) say where the firmware stands.
      return;
    }
    if (m.resend >= 0 || transient(code)) {
      start_resync(m.resend);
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

  void on_silence(double rto) {
    const double now = link_.now_s();
    // Lines unanswered always have the reply timeout running (a go-back may have reset it and
    // sent nothing, the window being full).
    if (ack_since_ < 0 && send_pos_ - 1 > accepted_) ack_since_ = now;
    if (resyncing_) {
      if (now - resync_at_ > std::min(rto, o_.resync_timeout_s)) {
        ++result_.timeouts;
        // Only silence says the link got slower; answers that came damaged say nothing of that.
        if (last_heard_ < resync_at_) s_.rtt_.backoff();
        // Two probes agreed, and the fence came damaged (or lost its line end): that will do.
        if (agreed_resend() >= 0) return end_resync(nullptr, free_, false);
        start_resync();
        round_timed_ = false;  // the fence that comes next may be the old round's
      }
      return;
    }
    if (phase_ == Phase::kStreaming && ack_since_ >= 0 && send_pos_ - 1 > accepted_ &&
        now - ack_since_ > rto) {
      ++result_.timeouts;
      if (last_heard_ < ack_since_) s_.rtt_.backoff();
      window_ = std::max(kMinWindow, window_ / 2);
      return start_resync();  // a line or its OK was lost, or a line never ended
    }
    if (phase_ == Phase::kStreaming && confirm_sent_ && now - confirm_at_ > rto) {
      confirm_sent_ = false;  // the confirming STATUS or its answer was lost: ask again
    }
    if (phase_ == Phase::kStreaming && !confirm_sent_ && all_logged() &&
        accepted_ == log_.end() - 1 && done_ < accepted_ && done_gap_s_ > 0 &&
        now - last_heard_ > std::max(rto, 4 * done_gap_s_)) {
      // All is accepted and the DONEs stopped coming for four of their intervals: the last ones
      // came damaged. STATUS says whether all has run, rather than the quiet probe's long wait.
      ++result_.garbled_probes;
      confirm_now();
    }
    if (phase_ == Phase::kStreaming && probe_at_ < 0 && now - last_heard_ > o_.quiet_probe_s) {
      send("STATUS\n");  // nothing heard for long: is it alive? (a lost DONE, too)
      probe_at_ = now;
    } else if (probe_at_ >= 0 && now - probe_at_ > o_.reply_timeout_s) {
      throw LinkError("the machine stopped answering (no reply to STATUS for " +
                      std::to_string(static_cast<int>(o_.reply_timeout_s)) + " s)");
    }
    if (phase_ != Phase::kStreaming && now > stop_deadline_) {
      throw LinkError("the machine did not confirm stopping and lifting the pen");
    }
  }

  // `wanted`: the RESEND that started it, -1 when none did.
  void start_resync(long wanted = -1) {
    const bool first_round = !resyncing_;
    if (synced_ && first_round) ++result_.resyncs;
    round_timed_ = true;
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
    // Three probes: any two answers that agree will do. A round that failed was on a noisy
    // line, where most answers come damaged: the next ones send six.
    const std::string probe = numbered_line(0, "STATUS");
    const int probes = first_round ? 3 : 8;
    std::string round = "\n";
    for (int i = 0; i < probes; ++i) round += probe;
    send(round + "STATUS\n", probes + 1);
    if (synced_ && phase_ == Phase::kStreaming) speculate(first_round ? wanted : agreed_resend());
  }

  // Keeps the firmware fed while the resync finds where numbering stands: the lines it most
  // likely wants next (from the RESENDs heard, else the oldest not accepted) go right behind each
  // round's fence, so that the firmware takes them a round trip sooner, and goes on taking lines
  // while rounds fail on a noisy line. A wrong guess costs nothing but bytes: the firmware runs
  // a number only when it is the one it expects, and end_resync() knows which of their refusals
  // to ignore (those of earlier rounds come before the fence).
  void speculate(long wanted) {
    spec_from_ = wanted > accepted_ && wanted <= sent_high_ ? wanted : accepted_ + 1;
    spec_end_ = std::min(sent_high_ + 1, spec_from_ + kSpeculativeLines);
    if (spec_end_ <= spec_from_) {
      spec_from_ = spec_end_ = -1;
      return;
    }
    spec_at_ = link_.now_s();
    for (long n = spec_from_; n < spec_end_; ++n) transmit(n);
  }

  // A round trip timed on a line sent once, from its first sending to its own OK.
  void sample_round_trip(long id) {
    while (!first_sent_.empty() && first_sent_.front().first < id) first_sent_.pop_front();
    if (first_sent_.empty() || first_sent_.front().first != id) return;
    s_.rtt_.sample(link_.now_s() - first_sent_.front().second);
    first_sent_.pop_front();
  }

  // The fence came: its STATUS, or (when that came damaged) the OK after it.
  // `at_fence`: this is the round's fence (or its last answer), not a timeout's guess.
  void end_resync(const Message* status, long free, bool at_fence = true) {
    resyncing_ = false;
    swallow_ok_ = status != nullptr;
    // A round answered in full times a round trip too (the first resync of a job has no line's).
    if (round_timed_ && at_fence) s_.rtt_.sample(link_.now_s() - resync_at_);
    // Two answers must agree (one number alone may be damaged): the newest number given twice.
    // The probes' answers are the newest and all give the number expected at the fence; an
    // older answer (to a line in flight) gives the same or, when a line was accepted after it,
    // a smaller one, which costs lines sent again that the firmware refuses, nothing more.
    const long e = agreed_resend();
    if (e < 0) {
      if (++no_resend_rounds_ > o_.max_resyncs) {
        throw LinkError("the machine did not tell where line numbering stands after " +
                        std::to_string(o_.max_resyncs) +
                        " tries (no RESEND to N0 STATUS: does its firmware have the integrity "
                        "layer of docs/protocol.md?)");
      }
      return start_resync();
    }
    no_resend_rounds_ = 0;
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
      if (e > sent_high_ + 1) return start_resync();  // a line never sent: a damaged number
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
    // The firmware answers in order: when the fence is this round's own, all that is due is its
    // OK and the speculative lines' answers. Else what more is due is the later round's: old news,
    // as after a go-back.
    const long spec = spec_from_ >= 0 ? spec_end_ - spec_from_ : 0;
    const long after_fence = spec + (status ? 1 : 0);
    if (round_timed_ && at_fence) answers_due_ = after_fence;
    old_answers_ = std::max(0L, answers_due_ - after_fence);
    settle_speculation(e);
    if (!status) return;
    paused_sent_ = status->state == "PAUSED";  // the turn sends PAUSE or RESUME if that is wrong
    machine_state(*status);
  }

  // The newest RESEND number the resync heard at least twice, -1 when none.
  long agreed_resend() const {
    for (size_t i = resend_seen_.size(); i-- > 1;) {
      for (size_t j = i; j-- > 0;) {
        if (resend_seen_[j] == resend_seen_[i]) return resend_seen_[i];
      }
    }
    return -1;
  }

  // At the fence, with `e` the number the firmware wants: this round's speculative lines from e
  // on are in flight behind the fence and are not sent again; each one below e-1 is answered
  // with a RESEND:e that only says it came before e (and e-1 with its OK again).
  void settle_speculation(long e) {
    stale_left_ = 0;
    if (spec_from_ >= 0 && synced_) {
      if (e >= spec_from_ && e < spec_end_) {
        send_pos_ = spec_end_;
        ack_since_ = spec_at_;
      }
      stale_resend_ = e;
      stale_left_ = e < spec_from_ ? spec_end_ - spec_from_
                                   : std::max(0L, std::min(spec_end_, e - 1) - spec_from_);
    }
    spec_from_ = spec_end_ = -1;
  }

  void accept_to(long number) {
    no_resend_rounds_ = 0;  // lines are taken: the rounds that fail fail on noise
    // Each line taken widens the window again, by one per window's worth (additive increase).
    if (number > accepted_) {
      window_ = std::min(static_cast<double>(capacity_),
                         window_ + static_cast<double>(number - accepted_) / window_);
    }
    for (long n = told_ + 1; n <= number; ++n) {
      const LineLog::Entry& e = log_.at(n);
      if (e.kind == LineLog::Kind::kMove && o_.on_move) o_.on_move(e.move, MoveEvent::kAccepted);
    }
    told_ = std::max(told_, number);
    accepted_ = number;
    send_pos_ = std::max(send_pos_, number + 1);  // a go-back went back too far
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
    send("STOP\n");
    phase_ = Phase::kStopping;
    resyncing_ = false;
    spec_from_ = spec_end_ = -1;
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
  // Lines sent once and not yet answered, with when: their OK times a round trip.
  std::deque<std::pair<long, double>> first_sent_;
  double partial_since_ = -1;  // since when a reply has waited for its line end
  // The speculative lines of the resync under way ([from, end), -1 when none) and when they went.
  static constexpr long kSpeculativeLines = 4;
  long spec_from_ = -1, spec_end_ = -1;
  double spec_at_ = 0;
  bool round_timed_ = false;  // this round's fence is its own (no round before it timed out)
  // Refusals of speculative lines still to come after a resync: RESEND:stale_resend_, that many.
  long stale_resend_ = -1, stale_left_ = 0;
  long answers_due_ = 0;       // final replies still to come for what was sent (an estimate: a lost
                               // line end merges two lines into one reply)
  long old_answers_ = 0;       // of those, the ones to lines sent before the last go-back
  bool control_sent_ = false;  // a PAUSE or RESUME awaits its OK
  double last_done_at_ = 0, done_gap_s_ = 0;  // when the last DONE came; their smoothed interval
  // Lines sent ahead of their answers at most (besides the firmware's free slots).
  static constexpr double kMinWindow = 2;
  long capacity_ = 1;
  double window_ = 1;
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
