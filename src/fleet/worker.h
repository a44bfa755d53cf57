// A fleet worker: one machine's loop over the shared queue. It claims the next job, writes it with
// the same pipeline as `penscript write` (journal, progress, the closing home check), reports its
// progress and heartbeats, and takes the next. A job that does not finish stays with this machine,
// needing attention, with its journal's resume point: its paper is in this machine. Once a person
// confirms it, this worker continues it from the first move not completed.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "fleet/queue.h"
#include "journal/journal.h"
#include "link/streamer.h"
#include "machine/profile.h"

namespace fleet {

struct WorkerOptions {
  std::string machine;       // this machine's name in the queue
  bool until_empty = false;  // stop when nothing is waiting for this machine
  double poll_s = 2;         // between claims while nothing waits
  double heartbeat_s = 2;    // while writing
  // Before each claim, machines silent this long are shown offline and their jobs released
  // (Queue::reap), so that a fleet needs no one else to notice a dead machine. 0: never.
  double offline_after_s = 60;
  double speed = 1;        // machine time per wall time (the virtual machine's speed-up)
  bool home_check = true;  // after each job, home and check for lost steps
  // A real machine needs a person to put in each page after the first: the job then stops before
  // it, needing attention, and goes on from that page once confirmed. The virtual machine does not.
  bool stop_for_sheets = true;
  const std::atomic<bool>* stop = nullptr;  // true: finish the move, lift the pen, take no more
  // The machine's clock in seconds (the virtual machine's own time, without its waits for the
  // host), so that each job's "done" line says how long it took the machine; empty for a real
  // machine.
  std::function<double()> machine_clock_s;
};

// What the worker tells a person (a line each).
using WorkerLog = std::function<void(const std::string&)>;

struct WorkerSummary {
  int done = 0, failed = 0, need_attention = 0;
};

// Runs until `options.stop`, or with until_empty until no job is left for this machine. While the
// queue cannot be reached (QueueUnreachable: a PostgreSQL server restarting) it takes no new job
// and waits for it; a job being written then stops after the move with the pen lifted, and goes
// on from its journal once the queue answers and still gives it to this machine. Throws
// QueueError when the queue refuses a report (the job was taken from this machine) and
// link::LinkError when the machine is lost (its job then needs attention).
WorkerSummary run_worker(Queue& queue, link::Streamer& streamer, const machine::Profile& profile,
                         journal::Journal& journal, const WorkerOptions& options,
                         const WorkerLog& log);

// The resume point a job needing attention keeps: its journal and job there.
std::string resume_point_json(const std::string& journal_path, int64_t journal_job);
int64_t journal_job_of(const std::string& resume_point);  // 0 when none

}  // namespace fleet
