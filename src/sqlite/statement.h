// A prepared SQLite statement that finalizes itself, so an early return or a throw never leaks it.
// Shared by the job journal (src/journal) and the web server's store (src/server/store.cpp); each
// throws its own error type with its own prefix ("journal: ", "store: ") and SQLite's message.
// Header-only: both already link SQLite.
#pragma once
#include <sqlite3.h>

#include <cstdint>
#include <string>

namespace sqlite {

template <class Error>
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const char* prefix) : db_(db), prefix_(prefix) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail();
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& s) {
    sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  // True while there is a row; false when done; throws Error otherwise.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail();
    return false;
  }
  std::string text(int col) {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  int64_t integer(int col) { return sqlite3_column_int64(stmt_, col); }

 private:
  [[noreturn]] void fail() { throw Error(std::string(prefix_) + sqlite3_errmsg(db_)); }

  sqlite3* db_;
  const char* prefix_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace sqlite
