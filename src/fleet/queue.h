// The job queue that a fleet of machines shares (issue 24): people add batches of documents, each
// machine's worker claims the next job, reports its progress, and finishes it. One interface, two
// stores behind it: an SQLite file for machines on one computer, PostgreSQL for several computers.
//
// A job's life: waiting -> claimed (by a machine) -> writing -> done | failed | needs_attention.
// A job interrupted while writing needs attention and stays with its machine, because its paper is
// in that machine: nobody else may take it, and that machine takes nothing else until a person
// confirms it (waiting again, for that machine only, from its resume point), requeues it (from the
// start, for any machine) or cancels it.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fleet {

// Every refusal and failure of the queue: an illegal transition, an unknown id, a bad URL, a
// database that is not a queue, a server that cannot be reached. The message says which.
class QueueError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The server could not be reached, or the connection was lost (before or during a commit): the
// queue may answer again later, unlike a refusal. A worker waits for it instead of giving up.
class QueueUnreachable : public QueueError {
 public:
  using QueueError::QueueError;
};

enum class JobState { waiting, claimed, writing, done, failed, needs_attention, cancelled };
enum class MachineState { idle, writing, paused, offline };

std::string to_string(JobState s);
std::string to_string(MachineState s);
JobState job_state_from_string(const std::string& s);  // throws QueueError

// One document to write, as a person adds it. `document` is opaque JSON text (the text and its
// page and engine options), stored as given; `seed` decides the handwriting, so a retried job
// writes the same ink.
struct NewJob {
  std::string title;
  std::string document;
  int64_t seed = 0;
};

struct Job {
  int64_t id = 0;
  int64_t batch = 0;
  std::string title;
  std::string document;
  int64_t seed = 0;
  JobState state = JobState::waiting;
  std::string machine;  // the machine that has it (or, once confirmed, the only one that may)
  int64_t moves_done = 0;
  int64_t moves_total = 0;
  std::string resume_point;  // opaque JSON from the machine's journal; empty when none
  std::string error;
  // Milliseconds since 1970 on the database's clock; 0 for a step not reached yet.
  int64_t created_ms = 0;
  int64_t updated_ms = 0;
  int64_t claimed_ms = 0;
  int64_t started_ms = 0;
  int64_t finished_ms = 0;
};

struct Machine {
  std::string name;
  MachineState state = MachineState::idle;
  int64_t last_heartbeat_ms = 0;
  std::optional<int64_t> current_job;  // claimed, writing, needing attention, or waiting for it
};

// What reap() changed.
struct Reaped {
  std::vector<std::string> machines;    // now shown offline
  std::vector<int64_t> returned;        // claimed but not started: waiting again, for anyone
  std::vector<int64_t> need_attention;  // started: stay with their machine
};

class Queue {
 public:
  virtual ~Queue() = default;

  // Adds the documents as one batch, all or none; returns their job ids in order.
  virtual std::vector<int64_t> add_batch(const std::vector<NewJob>& jobs) = 0;

  // The next job for `machine` (registering it and counting as a heartbeat), atomically: no two
  // claimers ever get the same job. First a job confirmed for this machine, then the oldest
  // waiting one. Nothing when the machine is paused or holds a job that needs attention; the
  // same job again when it already holds a claimed one; refused while it is writing one.
  virtual std::optional<Job> claim(const std::string& machine) = 0;

  // The worker's reports on its job. Each is refused unless `machine` holds the job in the state
  // the step starts from (claimed for start(), writing for the rest).
  virtual void start(int64_t id, const std::string& machine) = 0;
  // False when the job was cancelled meanwhile: the worker stops. An empty resume point keeps the
  // last one.
  virtual bool progress(int64_t id, const std::string& machine, int64_t moves_done,
                        int64_t moves_total, const std::string& resume_point = "") = 0;
  virtual void finish(int64_t id, const std::string& machine) = 0;
  virtual void fail(int64_t id, const std::string& machine, const std::string& error) = 0;
  virtual void needs_attention(int64_t id, const std::string& machine,
                               const std::string& resume_point, const std::string& error) = 0;

  // A person's decisions.
  virtual void confirm(int64_t id) = 0;  // needs_attention -> waiting, for its machine only
  virtual void cancel(int64_t id) = 0;   // waiting, claimed, writing, needs_attention
  virtual void requeue(int64_t id) = 0;  // failed, cancelled, needs_attention -> from the start
  virtual void pause(const std::string& machine) = 0;
  virtual void unpause(const std::string& machine) = 0;

  // A worker says it is alive (registering the machine); returns its state, so that it sees a
  // pause.
  virtual MachineState heartbeat(const std::string& machine) = 0;
  // Machines silent for at least `timeout_ms` are shown offline: their claimed jobs return to
  // waiting and their started ones need attention.
  virtual Reaped reap(int64_t timeout_ms) = 0;

  virtual Job job(int64_t id) = 0;  // throws QueueError for an unknown id
  virtual std::vector<Job> jobs() = 0;
  virtual std::vector<Machine> machines() = 0;
  virtual int64_t now_ms() = 0;  // the database's clock, that heartbeats are stamped with
};

// `sqlite:PATH`, `sqlite:` (the default file), or `postgresql://...` / `postgres://...` (a libpq
// connection URI). Creates or migrates the schema; throws QueueError with the reason otherwise.
std::unique_ptr<Queue> open_queue(const std::string& url);

// $XDG_DATA_HOME/penscript/queue.db, else ~/.local/share/penscript/queue.db.
std::string default_queue_path();
// The URL `penscript queue` uses without --queue: $PENSCRIPT_QUEUE, else
// sqlite:default_queue_path().
std::string default_queue_url();

}  // namespace fleet
