// The queue's database in an SQLite file: WAL, so that readers never wait for the writer, a busy
// timeout, so that many workers' writes queue up instead of failing, and every write transaction
// BEGIN IMMEDIATE, so that it holds the write lock from its first read (a claim reads the next
// waiting job and takes it with nobody in between).
#include <sqlite3.h>

#include <filesystem>

#include "fleet/queue.h"
#include "fleet/sql_db.h"

namespace fleet::sql {
namespace {

constexpr int kBusyTimeoutMs = 30000;  // 50 workers claiming at once wait their turn

class SqliteTx : public Tx {
 public:
  SqliteTx(sqlite3* db, const std::string& path) : db_(db), path_(path) {}

  Rows exec(const std::string& sql, const std::vector<Value>& params) override {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) fail();
    std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> guard(stmt, sqlite3_finalize);
    for (size_t i = 0; i < params.size(); ++i) {
      const int at = sqlite3_bind_parameter_index(stmt, ("$" + std::to_string(i + 1)).c_str());
      if (at == 0) continue;  // a parameter this statement does not use
      const Value& v = params[i];
      if (std::holds_alternative<int64_t>(v)) {
        sqlite3_bind_int64(stmt, at, std::get<int64_t>(v));
      } else if (std::holds_alternative<std::string>(v)) {
        const std::string& s = std::get<std::string>(v);
        sqlite3_bind_text(stmt, at, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
      } else {
        sqlite3_bind_null(stmt, at);
      }
    }
    Rows rows;
    for (;;) {
      const int rc = sqlite3_step(stmt);
      if (rc == SQLITE_DONE) break;
      if (rc != SQLITE_ROW) fail();
      Row row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        const unsigned char* t = sqlite3_column_text(stmt, c);
        if (t)
          row.emplace_back(std::string(reinterpret_cast<const char*>(t),
                                       static_cast<size_t>(sqlite3_column_bytes(stmt, c))));
        else
          row.emplace_back(std::nullopt);
      }
      rows.push_back(std::move(row));
    }
    return rows;
  }

  [[noreturn]] void fail() {
    const int code = sqlite3_errcode(db_);
    if (code == SQLITE_NOTADB)
      throw QueueError("queue: " + path_ + " is not an SQLite database (" + sqlite3_errmsg(db_) +
                       ")");
    throw QueueError("queue: " + path_ + ": " + sqlite3_errmsg(db_));
  }

 private:
  sqlite3* db_;
  const std::string& path_;
};

class SqliteDb : public Db {
 public:
  explicit SqliteDb(const std::string& path) : path_(path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    if (ec) throw QueueError("queue: cannot create " + parent.string() + ": " + ec.message());
    if (sqlite3_open_v2(path.c_str(), &db_,
                        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                        nullptr) != SQLITE_OK) {
      const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw QueueError("queue: cannot open " + path + ": " + msg);
    }
    sqlite3_busy_timeout(db_, kBusyTimeoutMs);
    try {
      SqliteTx tx(db_, path_);
      tx.exec("PRAGMA journal_mode=WAL", {});
      tx.exec("PRAGMA foreign_keys=ON", {});
    } catch (...) {
      sqlite3_close(db_);
      throw;
    }
    dialect_.id_column = "INTEGER PRIMARY KEY AUTOINCREMENT";
    dialect_.skip_locked = "";  // the write lock is already the database's
    dialect_.now_ms = "CAST((julianday('now') - 2440587.5) * 86400000 AS INTEGER)";
    dialect_.list_tables =
        "SELECT name FROM sqlite_master WHERE type = 'table' AND "
        "name NOT LIKE 'sqlite_%'";
  }
  ~SqliteDb() override { sqlite3_close(db_); }

  void transact(bool write, const std::function<void(Tx&)>& fn) override {
    SqliteTx tx(db_, path_);
    tx.exec(write ? "BEGIN IMMEDIATE" : "BEGIN", {});
    try {
      fn(tx);
      tx.exec("COMMIT", {});
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
  const Dialect& dialect() const override { return dialect_; }
  std::string describe() const override { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  Dialect dialect_;
};

}  // namespace

std::unique_ptr<Db> open_sqlite(const std::string& path) {
  return std::make_unique<SqliteDb>(path);
}

}  // namespace fleet::sql
