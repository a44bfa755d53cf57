// The little that the queue needs of a SQL database, so that one implementation of the queue
// (sql_queue.cpp) runs on both SQLite and PostgreSQL. Statements use $1, $2, ... for parameters on
// both; results come back as text (NULL as nullopt).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fleet::sql {

using Value = std::variant<std::nullptr_t, int64_t, std::string>;
using Row = std::vector<std::optional<std::string>>;
using Rows = std::vector<Row>;

class Tx {
 public:
  virtual ~Tx() = default;
  virtual Rows exec(const std::string& sql, const std::vector<Value>& params = {}) = 0;
};

// What differs between the two databases, as SQL fragments.
struct Dialect {
  std::string id_column;       // an auto-increment primary key that never reuses an id
  std::string skip_locked;     // after a SELECT that picks a row to claim
  std::string now_ms;          // milliseconds since 1970 on the database's clock
  std::string list_tables;     // the names of the tables in the queue's schema, one per row
  std::string migration_lock;  // serialises schema creation between processes; empty if not needed
};

class Db {
 public:
  virtual ~Db() = default;
  // Runs `fn` in one transaction (a write transaction when `write`), committed when it returns
  // and rolled back when it throws. `fn` may run twice (after a lost connection that never
  // reached the commit), so it must only assign, not accumulate.
  virtual void transact(bool write, const std::function<void(Tx&)>& fn) = 0;
  virtual const Dialect& dialect() const = 0;
  virtual std::string describe() const = 0;  // for messages: "queue.db", "the PostgreSQL server"
};

std::unique_ptr<Db> open_sqlite(const std::string& path);
std::unique_ptr<Db> open_postgres(const std::string& url);

}  // namespace fleet::sql
