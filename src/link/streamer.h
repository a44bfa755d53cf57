// Streams a job to the firmware over any Transport, with the protocol's flow control: a MOVE goes
// out only while the firmware's last reported FREE, less the commands sent but not yet
// acknowledged, leaves room; the queue is refilled as soon as there is room, so it does not run
// dry. Every queued command of a job goes out numbered and checksummed (the integrity layer of
// docs/protocol.md): the firmware runs each number at most once and in order, and the streamer
// resends from the number it asks for, so a damaged, lost or doubled byte neither skips nor
// repeats a move (streamer_run.cpp says how). Commands a person types (command()) stay plain lines.
#pragma once
#include <atomic>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "link/protocol.h"
#include "link/rtt_estimator.h"
#include "link/transport.h"
#include "machine/job.h"

namespace penscript::link {

// A move's life, as StreamOptions::on_move reports it: written to the port, queued by the firmware
// (its OK), finished (its DONE). A job journal records these to know where to resume.
enum class MoveEvent { kSent, kAccepted, kDone };

struct StreamOptions {
  double banner_timeout_s =
      6.0;                       // no READY and no reply to STATUS by then: not a penscript machine
  double status_probe_s = 1.0;   // no banner this long: send STATUS (a running device is silent)
  double reply_timeout_s = 5.0;  // an immediate command's reply
  double quiet_probe_s = 5.0;    // nothing heard this long while moving: ask STATUS, is it alive?
  double stop_timeout_s = 120.0;  // stopping and lifting the pen after an error or Ctrl-C
  bool home = true;               // HOME before the first move
  // HOME again after the last move, and take the firmware's DRIFT report of it: whether the
  // carriage was where the firmware believed (StreamResult::home_check). Homing lifts the pen
  // first, so it is safe wherever the job ended.
  bool home_check = false;
  int32_t pen_up_z = 0;  // Z target (steps) of the safe stop's pen lift
  // A numbered line unanswered for the reply timeout: find where it stands. The timeout follows
  // the round trip measured on the link (link/rtt_estimator.h: smoothed round trip plus four
  // deviations), within these bounds: about the floor on a USB cable (a millisecond's round
  // trip), more on a Bluetooth adapter, never longer than ack_timeout_s (before any round trip
  // is measured, it is that). The floor keeps most of a loaded computer's scheduling hiccups
  // from timing out answers that were merely late (harmless: a resync that keeps the firmware
  // fed, but bytes on the line); 5 ms against 10 ms took a fifth off a job at 1 % of each fault
  // (docs/benchmarks.md) and changed nothing at 0.1 % or fault-free.
  double ack_timeout_s = 1.0;
  double ack_timeout_floor_s = 0.005;
  double resync_timeout_s = 1.0;  // a resync's probes unanswered for the reply timeout, at most
                                  // this: probe again
  int max_resyncs = 16;  // resyncs in a row that hear nothing, or no RESEND, before giving up
  std::vector<double> move_time_s;  // estimated time of each move (machine/job_time.h), for the ETA
  // Called once per event per move index of the job being run, each move's events in the order
  // kSent, kAccepted, kDone and the moves in job order (a resent line is not sent again as far as
  // this is concerned: it reports what the machine has, not the traffic).
  std::function<void(long move, MoveEvent event)> on_move;
};

struct Progress {
  size_t sent = 0, done = 0, total = 0;  // moves
  double drawn_mm = 0, total_draw_mm = 0;
  double elapsed_s = 0, remaining_s = -1;  // -1: not known yet
  size_t underruns = 0;
  int stroke = -1;  // stroke of the last finished move
  // The index of the first move whose DONE was not seen (== total when all are done): where a
  // resumed job starts.
  size_t first_undone = 0;
};

// The end-of-job home check: per axis, the steps between where the firmware found the switch and
// where its count said it was (DRIFT). Positive: the carriage was nearer the switch than believed
// (steps lost moving away from it); 0: nothing lost. A real switch closes within a step or so.
struct HomeCheck {
  bool reported = false;  // the DRIFT came (a check was asked, the machine was homed, it finished)
  long drift[3] = {0, 0, 0};
  static constexpr long kToleranceSteps = 2;
  bool lost_steps() const;
  // "no steps lost (X 0, Y 0, Z 0)" or "X lost 16 steps (the carriage was 16 steps nearer its
  // switch than the firmware believed); Y 0, Z 0".
  std::string text() const;
};

struct StreamResult {
  // kReset: the machine restarted mid-job (its READY banner came): its position is lost and
  // nothing more was sent, not even a pen lift (it needs HOME first). kLinkLost: the port closed
  // or the machine stopped answering. For both, progress.first_undone says where to resume.
  enum class Outcome { kDone, kCancelled, kRefused, kAlarm, kReset, kLinkLost };
  Outcome outcome = Outcome::kDone;
  Progress progress;
  size_t max_in_flight = 0;   // most queued commands sent and not finished at once
  bool pen_lifted = false;    // a safe stop ended with the pen-up move done
  std::string message;        // what went wrong, for anything but kDone
  size_t resends = 0;         // numbered lines sent again (after the firmware asked, or a timeout)
  size_t resyncs = 0;         // times the streamer asked the firmware where numbering stands
  size_t garbled = 0;         // replies that came damaged (not exactly a message) and were ignored
  size_t max_lines_kept = 0;  // most numbered lines held for resends at once (bounded by the queue)
  size_t go_backs = 0;        // times it sent again from a line the firmware asked for
  size_t timeouts = 0;        // lines or resync probes that went unanswered for the reply timeout
  size_t garbled_probes = 0;  // resyncs or STATUS probes started at once by a damaged reply
  double reply_timeout_s = 0;  // the reply timeout at the end of the job (the RTT estimate's)
  HomeCheck home_check;        // with StreamOptions::home_check, on a job that finished
};

// What the machine said when the streamer connected.
struct MachineInfo {
  std::string version;
  long capacity = -1;                       // queue slots
  long max_x = -1, max_y = -1, max_z = -1;  // from LIMITS, -1 when unknown
  bool saw_banner = false;
};

class Streamer {
 public:
  using ProgressFn = std::function<void(const Progress&)>;
  Streamer(Transport& transport, StreamOptions options);

  // Waits for the READY banner (sending STATUS if none comes), then asks LIMITS. Throws LinkError.
  MachineInfo connect();
  // Asks LIMITS again (after CONFIG changed the travel: link/machine_settings.h) into info().
  void read_limits();
  // Streams the whole job. Checks it against the firmware's LIMITS before sending a byte (throws
  // LinkError naming the move). On an ERR or ALARM, or when `cancel` becomes true: stops, lifts the
  // pen (not after an ALARM: the machine then takes only HOME) and says how far it got.
  StreamResult run(const machine::Job& job, const ProgressFn& progress,
                   const std::atomic<bool>* cancel = nullptr);
  const MachineInfo& info() const { return info_; }
  // The round trips measured on this connection (kept from job to job).
  const RttEstimator& rtt() const { return rtt_; }
  // Per-job settings (homing, the ETA's move times) may change between runs on one connection.
  StreamOptions& options() { return options_; }
  // Feed hold from any thread: a running job sends PAUSE (the machine brakes to rest mid-path) or
  // RESUME at its next turn of the loop; a stop (cancel) while paused still stops and lifts.
  void set_paused(bool paused) { pause_wanted_ = paused; }
  bool paused() const { return pause_wanted_.load(); }
  // An immediate command while no job runs (STATUS, LIMITS): the lines before its OK. Throws
  // LinkError on ERR or no reply.
  std::vector<Message> command(const std::string& line) { return immediate(line); }

 private:
  class Run;  // one job on the link (streamer_run.cpp)

  bool next_line(double timeout_s, std::string& line);
  void send(const std::string& line);  // a plain line that waits for its reply
  // Sends an immediate command and returns the lines before its OK; throws LinkError on
  // ERR/timeout.
  std::vector<Message> immediate(const std::string& command);
  void check_limits(const machine::Job& job) const;

  Transport& link_;
  StreamOptions options_;
  MachineInfo info_;
  std::string buffer_;
  std::deque<std::string> pending_;  // plain lines sent, waiting for their reply, in order
  std::atomic<bool> pause_wanted_{false};
  RttEstimator rtt_;
};

}  // namespace penscript::link
