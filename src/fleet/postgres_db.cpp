// The queue's database on a PostgreSQL server (libpqxx). Read committed transactions; a claim
// takes its row with SELECT ... FOR UPDATE SKIP LOCKED, so concurrent claimers pass each other by
// instead of waiting. A connection lost before the commit (the server restarted, a network
// blip) is made anew and the transaction run again once; a commit whose outcome is unknown is
// reported as such, never repeated.
#include <pqxx/pqxx>

#include "fleet/queue.h"
#include "fleet/sql_db.h"

namespace fleet::sql {
namespace {

// The URL without its password, for messages.
std::string without_password(const std::string& url) {
  const size_t scheme = url.find("://");
  if (scheme == std::string::npos) return url;
  const size_t start = scheme + 3;
  const size_t at = url.find('@', start);
  const size_t slash = url.find('/', start);
  if (at == std::string::npos || (slash != std::string::npos && slash < at)) return url;
  const size_t colon = url.find(':', start);
  if (colon == std::string::npos || colon > at) return url;
  return url.substr(0, colon) + ":***" + url.substr(at);
}

// libpq waits for an unreachable host as long as the kernel does (minutes); a worker should hear
// sooner that its server is gone.
std::string with_connect_timeout(const std::string& url) {
  if (url.find("connect_timeout=") != std::string::npos) return url;
  return url + (url.find('?') == std::string::npos ? "?" : "&") + "connect_timeout=10";
}

class PgTx : public Tx {
 public:
  explicit PgTx(pqxx::work& w) : w_(w) {}
  Rows exec(const std::string& sql, const std::vector<Value>& params) override {
    std::vector<std::string> text(params.size());
    std::vector<const char*> args(params.size(), nullptr);
    for (size_t i = 0; i < params.size(); ++i) {
      if (std::holds_alternative<int64_t>(params[i])) {
        text[i] = std::to_string(std::get<int64_t>(params[i]));
        args[i] = text[i].c_str();
      } else if (std::holds_alternative<std::string>(params[i])) {
        args[i] = std::get<std::string>(params[i]).c_str();
      }
    }
    const pqxx::result r = w_.exec_params(sql, pqxx::prepare::make_dynamic_params(args));
    Rows rows;
    rows.reserve(r.size());
    for (const pqxx::row& pr : r) {
      Row row;
      for (const pqxx::field& f : pr) {
        if (f.is_null())
          row.emplace_back(std::nullopt);
        else
          row.emplace_back(std::string(f.c_str(), f.size()));
      }
      rows.push_back(std::move(row));
    }
    return rows;
  }

 private:
  pqxx::work& w_;
};

class PostgresDb : public Db {
 public:
  explicit PostgresDb(const std::string& url)
      : url_(with_connect_timeout(url)), shown_(without_password(url)) {
    dialect_.id_column = "BIGSERIAL PRIMARY KEY";
    dialect_.skip_locked = " FOR UPDATE SKIP LOCKED";
    dialect_.now_ms = "CAST(EXTRACT(EPOCH FROM clock_timestamp()) * 1000 AS BIGINT)";
    dialect_.list_tables = "SELECT tablename FROM pg_tables WHERE schemaname = current_schema()";
    dialect_.migration_lock = "SELECT pg_advisory_xact_lock(7201524)";  // any fixed number
    connect();
  }

  void transact(bool /*write*/, const std::function<void(Tx&)>& fn) override {
    for (int attempt = 0;; ++attempt) {
      try {
        if (!conn_ || !conn_->is_open()) connect();
        pqxx::work w(*conn_);
        PgTx tx(w);
        fn(tx);
        w.commit();
        return;
      } catch (const pqxx::in_doubt_error& e) {
        conn_.reset();
        throw QueueUnreachable("queue: lost " + shown_ +
                               " while committing; the change may or may not have been made "
                               "(see `penscript queue list`): " +
                               e.what());
      } catch (const pqxx::broken_connection& e) {
        conn_.reset();
        if (attempt == 0) continue;
        throw QueueUnreachable("queue: cannot reach the PostgreSQL server " + shown_ + ": " +
                               trimmed(e.what()));
      } catch (const pqxx::sql_error& e) {
        // A server shutting down ends its sessions with an error before the socket closes.
        const bool lost = !conn_ || !conn_->is_open() || e.sqlstate().rfind("57P", 0) == 0;
        if (lost) {
          conn_.reset();
          if (attempt == 0) continue;
          throw QueueUnreachable("queue: lost " + shown_ + ": " + trimmed(e.what()));
        }
        throw QueueError("queue: PostgreSQL " + shown_ + ": " + trimmed(e.what()));
      }
    }
  }
  const Dialect& dialect() const override { return dialect_; }
  std::string describe() const override { return shown_; }

 private:
  static std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }
  void connect() {
    try {
      conn_ = std::make_unique<pqxx::connection>(url_);
    } catch (const pqxx::broken_connection& e) {
      throw QueueUnreachable("queue: cannot reach the PostgreSQL server " + shown_ + ": " +
                             trimmed(e.what()));
    } catch (const std::exception& e) {  // a malformed URI, an unknown option
      throw QueueError("queue: cannot connect to " + shown_ + ": " + trimmed(e.what()));
    }
  }

  std::string url_, shown_;
  std::unique_ptr<pqxx::connection> conn_;
  Dialect dialect_;
};

}  // namespace

std::unique_ptr<Db> open_postgres(const std::string& url) {
  return std::make_unique<PostgresDb>(url);
}

}  // namespace fleet::sql
