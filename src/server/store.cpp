#include "store.h"

#include <sqlite3.h>

#include "sqlite/statement.h"

namespace server {

namespace {

// sqlite::Statement with this file's error and prefix.
class Statement : public sqlite::Statement<StoreError> {
 public:
  Statement(sqlite3* db, const char* sql) : sqlite::Statement<StoreError>(db, sql, "store: ") {}
};

JobRecord read_job(Statement& s) {
  return JobRecord{s.integer(0), s.text(1),    s.text(2), s.text(3),
                   s.integer(4), s.integer(5), s.text(6)};
}

}  // namespace

Store::Store(const std::string& path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError("store: cannot open " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 2000);
  exec("PRAGMA journal_mode=WAL");
  exec(
      "CREATE TABLE IF NOT EXISTS settings(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS jobs(id INTEGER PRIMARY KEY AUTOINCREMENT,"
      " created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')),"
      " request TEXT NOT NULL, state TEXT NOT NULL, moves_total INTEGER NOT NULL,"
      " moves_done INTEGER NOT NULL DEFAULT 0, message TEXT NOT NULL DEFAULT '');"
      "CREATE TABLE IF NOT EXISTS samples(id INTEGER PRIMARY KEY AUTOINCREMENT,"
      " style TEXT NOT NULL, text TEXT NOT NULL, ink TEXT NOT NULL,"
      " created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')));"
      "CREATE INDEX IF NOT EXISTS samples_by_style ON samples(style);"
      "CREATE TABLE IF NOT EXISTS drawings(id INTEGER PRIMARY KEY AUTOINCREMENT,"
      " name TEXT NOT NULL, kind TEXT NOT NULL, options TEXT NOT NULL, summary TEXT NOT NULL,"
      " content TEXT NOT NULL,"
      " created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')));");
}

Store::~Store() {
  sqlite3_close(db_);
}

void Store::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw StoreError("store: " + msg);
  }
}

std::optional<std::string> Store::setting(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT value FROM settings WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

void Store::set_setting(const std::string& key, const std::string& value) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "INSERT INTO settings(key, value) VALUES(?, ?) "
              "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
  s.bind(1, key).bind(2, value).step();
}

int64_t Store::add_job(const std::string& request_json, int64_t moves_total) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "INSERT INTO jobs(request, state, moves_total) VALUES(?, 'queued', ?)");
  s.bind(1, request_json).bind(2, moves_total).step();
  return sqlite3_last_insert_rowid(db_);
}

void Store::update_job(int64_t id, const std::string& state, int64_t moves_done,
                       const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "UPDATE jobs SET state = ?, moves_done = ?, message = ? WHERE id = ?");
  s.bind(1, state).bind(2, moves_done).bind(3, message).bind(4, id).step();
}

int Store::interrupt_unfinished() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "UPDATE jobs SET state = 'interrupted', message = 'the server stopped in the middle "
              "of the job' WHERE state IN ('queued', 'running', 'paused')");
  s.step();
  return sqlite3_changes(db_);
}

std::optional<JobRecord> Store::job(int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "SELECT id, created, request, state, moves_total, moves_done, message "
              "FROM jobs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::vector<JobRecord> Store::recent_jobs(int limit) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "SELECT id, created, request, state, moves_total, moves_done, message "
              "FROM jobs ORDER BY id DESC LIMIT ?");
  s.bind(1, static_cast<int64_t>(limit));
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_job(s));
  return out;
}

int64_t Store::add_sample(const std::string& style, const std::string& text,
                          const std::string& ink_json) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "INSERT INTO samples(style, text, ink) VALUES(?, ?, ?)");
  s.bind(1, style).bind(2, text).bind(3, ink_json).step();
  return sqlite3_last_insert_rowid(db_);
}

std::vector<int64_t> Store::add_samples(
    const std::string& style, const std::vector<std::pair<std::string, std::string>>& text_ink) {
  std::lock_guard<std::mutex> lock(mutex_);
  exec("BEGIN");
  std::vector<int64_t> ids;
  try {
    for (const auto& [text, ink] : text_ink) {
      Statement s(db_, "INSERT INTO samples(style, text, ink) VALUES(?, ?, ?)");
      s.bind(1, style).bind(2, text).bind(3, ink).step();
      ids.push_back(sqlite3_last_insert_rowid(db_));
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  return ids;
}

std::optional<SampleRecord> Store::sample(int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT id, style, text, ink, created FROM samples WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return SampleRecord{s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4)};
}

std::vector<SampleRecord> Store::samples(const std::string& style) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT id, style, text, ink, created FROM samples WHERE style = ? ORDER BY id");
  s.bind(1, style);
  std::vector<SampleRecord> out;
  while (s.step()) out.push_back({s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4)});
  return out;
}

std::vector<std::string> Store::styles() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT DISTINCT style FROM samples ORDER BY style");
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

bool Store::delete_sample(int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "DELETE FROM samples WHERE id = ?");
  s.bind(1, id).step();
  return sqlite3_changes(db_) > 0;
}

int64_t Store::add_drawing(const DrawingRecord& d) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "INSERT INTO drawings(name, kind, options, summary, content) VALUES(?, ?, ?, ?, ?)");
  s.bind(1, d.name).bind(2, d.kind).bind(3, d.options_json).bind(4, d.summary_json);
  s.bind(5, d.content).step();
  return sqlite3_last_insert_rowid(db_);
}

std::optional<DrawingRecord> Store::drawing(int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(
      db_, "SELECT id, name, kind, options, summary, content, created FROM drawings WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return DrawingRecord{s.integer(0), s.text(1), s.text(2), s.text(3),
                       s.text(4),    s.text(5), s.text(6)};
}

std::vector<DrawingRecord> Store::drawings() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT id, name, kind, options, summary, created FROM drawings ORDER BY id");
  std::vector<DrawingRecord> out;
  while (s.step()) {
    out.push_back({s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4), "", s.text(5)});
  }
  return out;
}

bool Store::delete_drawing(int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "DELETE FROM drawings WHERE id = ?");
  s.bind(1, id).step();
  return sqlite3_changes(db_) > 0;
}

}  // namespace server
