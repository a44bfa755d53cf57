#include "journal.h"

#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "machine/job_json.h"
#include "paths/user_data.h"
#include "sqlite/statement.h"

namespace journal {

namespace {

// sqlite::Statement with this file's error and prefix.
class Statement : public sqlite::Statement<JournalError> {
 public:
  Statement(sqlite3* db, const char* sql) : sqlite::Statement<JournalError>(db, sql, "journal: ") {}
};

// A process is ours to wait for only while it is alive and still a penscript (a pid may be reused).
bool penscript_alive(int64_t pid) {
  if (pid <= 0) return false;
  if (pid == static_cast<int64_t>(::getpid())) return true;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  if (!comm || !std::getline(comm, name)) return true;  // no /proc: trust kill()
  return name.find("penscript") != std::string::npos;
}

int64_t count(size_t n) {
  return static_cast<int64_t>(n);
}

}  // namespace

bool resumable(const std::string& state) {
  return state != kDone && state != kDiscarded;
}

size_t JobEntry::moves_total() const {
  size_t n = 0;
  for (const PageProgress& p : pages) n += p.total;
  return n;
}

size_t JobEntry::moves_done() const {
  size_t n = 0;
  for (const PageProgress& p : pages) n += p.done;
  return n;
}

size_t JobEntry::current_page() const {
  for (size_t i = 0; i < pages.size(); ++i) {
    if (pages[i].done < pages[i].total) return i;
  }
  return pages.size();
}

std::string Journal::default_path() {
  const std::optional<std::string> dir = paths::user_data_dir();
  if (!dir) throw JournalError("journal: neither XDG_DATA_HOME nor HOME is set");
  return *dir + "/journal.db";
}

Journal::Journal(const std::string& path) : path_(path) {
  if (path != ":memory:") {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    if (ec) throw JournalError("journal: cannot create " + parent.string() + ": " + ec.message());
  }
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw JournalError("journal: cannot open " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 2000);
  try {
    // WAL + NORMAL: a commit is a write to the log, durable against a crash of this process (the
    // kernel has it) without an fsync per batch; a power cut may lose the last batches, which a
    // resume redoes.
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
    exec("PRAGMA foreign_keys=ON");
    exec(
        "CREATE TABLE IF NOT EXISTS journal_jobs(id INTEGER PRIMARY KEY AUTOINCREMENT,"
        " created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')),"
        " updated TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')),"
        " state TEXT NOT NULL, source TEXT NOT NULL, profile TEXT NOT NULL,"
        " message TEXT NOT NULL DEFAULT '', pid INTEGER NOT NULL DEFAULT 0,"
        " resumes INTEGER NOT NULL DEFAULT 0);"
        "CREATE TABLE IF NOT EXISTS journal_pages("
        " job INTEGER NOT NULL REFERENCES journal_jobs(id) ON DELETE CASCADE,"
        " page INTEGER NOT NULL, moves TEXT NOT NULL, total INTEGER NOT NULL,"
        " sent INTEGER NOT NULL DEFAULT 0, accepted INTEGER NOT NULL DEFAULT 0,"
        " done INTEGER NOT NULL DEFAULT 0, PRIMARY KEY(job, page));");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Journal::~Journal() {
  sqlite3_close(db_);
}

void Journal::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw JournalError("journal " + path_ + ": " + msg);
  }
}

int64_t Journal::begin(const std::string& source_json, const std::string& profile_json,
                       const std::vector<machine::Job>& pages) {
  std::lock_guard<std::mutex> lock(mutex_);
  exec("BEGIN IMMEDIATE");
  try {
    Statement job(db_, "INSERT INTO journal_jobs(state, source, profile, pid) VALUES(?, ?, ?, ?)");
    job.bind(1, std::string(kRunning))
        .bind(2, source_json)
        .bind(3, profile_json)
        .bind(4, static_cast<int64_t>(::getpid()))
        .step();
    const int64_t id = sqlite3_last_insert_rowid(db_);
    for (size_t i = 0; i < pages.size(); ++i) {
      Statement page(db_, "INSERT INTO journal_pages(job, page, moves, total) VALUES(?, ?, ?, ?)");
      page.bind(1, id)
          .bind(2, count(i))
          .bind(3, machine::job_to_json(pages[i]))
          .bind(4, count(pages[i].moves.size()))
          .step();
    }
    exec("COMMIT");
    return id;
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
}

void Journal::save_progress(int64_t id, size_t page, const PageProgress& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "UPDATE journal_pages SET sent = max(sent, ?), accepted = max(accepted, ?),"
              " done = max(done, ?) WHERE job = ? AND page = ?");
  s.bind(1, count(std::min(p.sent, p.total)))
      .bind(2, count(std::min(p.accepted, p.total)))
      .bind(3, count(std::min(p.done, p.total)))
      .bind(4, id)
      .bind(5, count(page))
      .step();
}

void Journal::set_state(int64_t id, const std::string& state, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (state == kRunning) {
    Statement s(db_,
                "UPDATE journal_jobs SET state = ?, message = ?, pid = ?, resumes = resumes + 1,"
                " updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') WHERE id = ?");
    s.bind(1, state).bind(2, message).bind(3, static_cast<int64_t>(::getpid())).bind(4, id).step();
  } else {
    Statement s(db_,
                "UPDATE journal_jobs SET state = ?, message = ?,"
                " updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') WHERE id = ?");
    s.bind(1, state).bind(2, message).bind(3, id).step();
  }
  if (sqlite3_changes(db_) == 0) throw JournalError("journal: no job " + std::to_string(id));
}

size_t Journal::settle_orphans(bool all) {
  std::vector<int64_t> orphans;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Statement s(db_, "SELECT id, pid FROM journal_jobs WHERE state = ?");
    s.bind(1, std::string(kRunning));
    while (s.step()) {
      if (all || !penscript_alive(s.integer(1))) orphans.push_back(s.integer(0));
    }
  }
  for (int64_t id : orphans) {
    set_state(id, kInterrupted,
              "the program writing it ended in the middle of the job (a crash, or the server "
              "stopped): the machine's position is not known");
  }
  return orphans.size();
}

std::vector<JobEntry> Journal::query(const std::string& where, int64_t arg, int limit) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string sql =
      "SELECT id, created, updated, state, source, profile, message, pid, resumes"
      " FROM journal_jobs " +
      where + " ORDER BY id DESC LIMIT ?";
  Statement s(db_, sql.c_str());
  int next = 1;
  if (where.find('?') != std::string::npos) s.bind(next++, arg);
  s.bind(next, static_cast<int64_t>(limit));
  std::vector<JobEntry> out;
  while (s.step()) {
    JobEntry e;
    e.id = s.integer(0);
    e.created = s.text(1);
    e.updated = s.text(2);
    e.state = s.text(3);
    e.source_json = s.text(4);
    e.profile_json = s.text(5);
    e.message = s.text(6);
    e.pid = s.integer(7);
    e.resumes = static_cast<int>(s.integer(8));
    out.push_back(std::move(e));
  }
  for (JobEntry& e : out) {
    Statement p(
        db_, "SELECT total, sent, accepted, done FROM journal_pages WHERE job = ? ORDER BY page");
    p.bind(1, e.id);
    while (p.step()) {
      e.pages.push_back({static_cast<size_t>(p.integer(0)), static_cast<size_t>(p.integer(1)),
                         static_cast<size_t>(p.integer(2)), static_cast<size_t>(p.integer(3))});
    }
  }
  return out;
}

std::optional<JobEntry> Journal::job(int64_t id) {
  std::vector<JobEntry> found = query("WHERE id = ?", id, 1);
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

std::vector<JobEntry> Journal::recent(int limit) {
  return query("", 0, limit);
}

std::optional<JobEntry> Journal::last_resumable() {
  std::vector<JobEntry> found = query("WHERE state NOT IN ('done', 'discarded', 'running')", 0, 1);
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

machine::Job Journal::page_job(int64_t id, size_t page) {
  std::string text;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Statement s(db_, "SELECT moves FROM journal_pages WHERE job = ? AND page = ?");
    s.bind(1, id).bind(2, count(page));
    if (!s.step()) {
      throw JournalError("journal: job " + std::to_string(id) + " has no page " +
                         std::to_string(page + 1));
    }
    text = s.text(0);
  }
  try {
    return machine::job_from_json(text);
  } catch (const machine::JobFormatError& e) {
    throw JournalError("journal: job " + std::to_string(id) + " page " + std::to_string(page + 1) +
                       " cannot be read back: " + e.what());
  }
}

}  // namespace journal
