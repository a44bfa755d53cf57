// The job journal: every job the host sends, kept in one SQLite file so that a job interrupted by
// a host crash, a pulled cable or a firmware reset can be continued from the first move not
// completed (machine/resume.h).
//
// A job is what one `penscript write` (or one web write) asked for: its source (the text and the
// options, so a person sees what it was), the machine profile it was built for, and its pages,
// each a machine::Job with its progress. Moves are sent, accepted and completed in order, so a
// page's progress per move is three counts: moves [0, done) are complete, [done, accepted) are
// queued in the firmware, [accepted, sent) are on the wire.
//
// The file is in WAL mode with synchronous=NORMAL: a committed write survives a crash of the host
// process, and an uncommitted one is rolled back when the file is opened again. Progress is
// batched (journal/progress_writer.h); what a crash loses is at most the last batch, so `done`
// may lag behind the machine and a resume redoes a move, never skips one.
#pragma once
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "machine/job.h"

struct sqlite3;

namespace journal {

struct JournalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// running: being written (or its process died: see Journal::settle_orphans); done: every move
// completed; stopped: the user or the machine stopped it, pen lifted; interrupted: the link or the
// machine went away mid-job (reset, port closed, host crash); failed: an error before or after the
// moves; discarded: the user gave up on it.
const char* const kRunning = "running";
const char* const kDone = "done";
const char* const kStopped = "stopped";
const char* const kInterrupted = "interrupted";
const char* const kFailed = "failed";
const char* const kDiscarded = "discarded";

// Whether a job in `state` can be continued (anything but done and discarded).
bool resumable(const std::string& state);

struct PageProgress {
  size_t total = 0, sent = 0, accepted = 0, done = 0;
};

struct JobEntry {
  int64_t id = 0;
  std::string created, updated;  // UTC, ISO 8601
  std::string state;
  std::string source_json;   // what was asked, as the command or the API received it
  std::string profile_json;  // machine::profile_to_json of the profile the moves were built for
  std::string message;       // why it stopped
  int64_t pid = 0;           // the process writing it while running
  int resumes = 0;           // how many times it was continued
  std::vector<PageProgress> pages;

  size_t moves_total() const;
  size_t moves_done() const;
  // The first page with moves not completed (pages.size() when all are).
  size_t current_page() const;
};

class Journal {
 public:
  // Opens (creating) the file; ":memory:" for tests. Creates the parent folder of a path. Throws
  // JournalError saying what and where.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // $XDG_DATA_HOME/penscript/journal.db, else ~/.local/share/penscript/journal.db.
  static std::string default_path();
  const std::string& path() const { return path_; }

  // A new job in state running, owned by this process; returns its id.
  int64_t begin(const std::string& source_json, const std::string& profile_json,
                const std::vector<machine::Job>& pages);
  // Records a page's progress (one transaction). Counts never go backwards: a smaller value than
  // the one stored is ignored, so a late or repeated write cannot undo progress.
  void save_progress(int64_t id, size_t page, const PageProgress& progress);
  // Sets the state and message; `running` also takes ownership for this process and counts a
  // resume.
  void set_state(int64_t id, const std::string& state, const std::string& message = "");
  // Jobs left running by a process that no longer exists become interrupted (a host crash);
  // returns how many. `all`: every running job, whatever its process (a server starting up on its
  // own database).
  size_t settle_orphans(bool all = false);

  std::optional<JobEntry> job(int64_t id);
  machine::Job page_job(int64_t id, size_t page);  // throws JournalError
  std::vector<JobEntry> recent(int limit);
  // The most recent job that can be resumed now (not done, not discarded, not running), if any.
  std::optional<JobEntry> last_resumable();

 private:
  void exec(const char* sql);
  std::vector<JobEntry> query(const std::string& where, int64_t arg, int limit);
  std::string path_;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

}  // namespace journal
