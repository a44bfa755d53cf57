// Running planned jobs on a connected machine: page after page through the streamer, each move's
// life journaled as it is sent, accepted and done (so that wherever a run stops it can be resumed),
// a resumed page brought back pen-up to its first move not completed (machine/resume.h), and the
// closing home check. Nothing here prints or waits for a person: what a caller shows goes through a
// RunObserver, and a stop is asked for through a flag, so `penscript write`, `penscript plot`, the
// web server's worker and a fleet worker all run jobs the same way.
#pragma once
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "journal/journal.h"
#include "link/streamer.h"
#include "machine/profile.h"
#include "machine/resume.h"
#include "pipeline/page_job.h"

namespace pipeline {

// The streamer's options for this profile (the pen-up height a safe stop lifts to).
link::StreamOptions stream_options(const machine::Profile& profile);

// Waits for the machine (link::Streamer::connect) and sets the profile's settings on it, before
// anything moves; on every connect. Throws link::LinkError.
link::MachineInfo connect_machine(link::Streamer& streamer, const machine::Profile& profile);

// Journals `jobs` as a new running job from `source_json` (what was asked) for `profile`, before a
// byte is sent, numbering their journal pages in order; returns its id. Throws JournalError.
int64_t begin_journal(journal::Journal& journal, const std::string& source_json,
                      const machine::Profile& profile, std::vector<PageJob>& jobs);

// The journal's word for how a page ended. A stop the user or the machine asked for lifted the
// pen; anything else (a reset, a lost port, an alarm) left the machine's position unknown.
const char* journal_state(link::StreamResult::Outcome outcome);

struct RunOptions {
  bool home_first = true;   // HOME before the first page (later pages need none: the position is
                            // known)
  bool home_check = false;  // HOME after the last page and take the firmware's report of lost steps
  double speed = 1;         // machine time per wall-clock time (the virtual machine's speed-up),
                            // so that the ETA is in the caller's time
  journal::Journal* journal = nullptr;  // where progress and the end go (null: not journaled)
  int64_t journal_id = 0;
  const std::atomic<bool>* stop = nullptr;  // becomes true: stop between moves, pen lifted
};

struct PageProgress {
  size_t index;  // the page's place in the run
  const PageJob& page;
  const machine::ResumePlan& plan;  // plan.job is what is sent
  const link::Progress& link;       // in moves of plan.job
  size_t done;                      // moves of page.job complete
};

struct PageEnd {
  size_t index;
  const PageJob& page;
  const machine::ResumePlan& plan;
  const link::StreamResult& result;
  size_t done;        // moves of page.job complete
  bool checked_home;  // the closing home check was asked after this page
};

// What a caller shows of a run; every call comes from the thread that runs it.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Before each page after the first: empty to go on, or why not (a fresh sheet that did not
  // come): the run then ends stopped, and can be resumed from that page.
  virtual std::string before_page(const PageJob&) { return {}; }
  virtual void page_started(size_t /*index*/, const PageJob&, const machine::ResumePlan&) {}
  virtual void progress(const PageProgress&) {}
  virtual void page_finished(const PageEnd&) {}
};

struct RunResult {
  link::StreamResult::Outcome outcome = link::StreamResult::Outcome::kDone;  // of the last page run
  std::string state = journal::kDone;  // the journal's word for the whole run
  std::string message;                 // why it ended, when not done
  bool pen_lifted = false;             // the last page's stop lifted the pen
  size_t pages_run = 0;
  size_t moves_done = 0;      // moves completed in this run, beyond each page's `first`
  bool lost_steps = false;    // the closing home check found the carriage off
  bool no_next_page = false;  // before_page() ended the run
};

// Runs `pages` in order, stopping at the first that does not finish. No pages with home_first:
// only a homing. With a journal, it records the end (failed, with the error, when it throws:
// link::LinkError, a journal error). The streamer's per-job options are set for each page and
// left as they were otherwise (its pause is the caller's, through Streamer::set_paused).
RunResult run_jobs(link::Streamer& streamer, const machine::Profile& profile,
                   const std::vector<PageJob>& pages, const RunOptions& options,
                   RunObserver& observer);

}  // namespace pipeline
