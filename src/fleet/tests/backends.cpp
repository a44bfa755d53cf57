#include "backends.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <pqxx/pqxx>
#include <stdexcept>

namespace fleet::testing {
namespace {

std::string db_name(const std::string& name) {
  std::string out = "t_";
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? std::tolower(c) : '_';
  return out.substr(0, 60);
}

std::string admin_url() {
  return postgres_url(FLEET_PG_DIR, "postgres");
}

}  // namespace

std::string backend_name(Backend b) {
  return b == Backend::sqlite ? "sqlite" : "postgres";
}

void PrintTo(Backend b, std::ostream* os) {
  *os << backend_name(b);
}

bool tools_required() {
  const char* v = std::getenv("PENSCRIPT_REQUIRE_TEST_TOOLS");
  return v && std::string(v) == "1";
}

std::string postgres_url(const std::string& dir, const std::string& db) {
  return "postgresql://postgres@/" + db + "?host=" + dir;
}

bool postgres_available(std::string& why) {
  try {
    pqxx::connection c(admin_url());
    return true;
  } catch (const std::exception& e) {
    why = std::string("no PostgreSQL server in ") + FLEET_PG_DIR +
          " (the CTest fixture fleet_postgres_start starts it; by hand: " FLEET_PG_SCRIPT
          " start " FLEET_PG_DIR "): " +
          e.what();
    return false;
  }
}

std::string fresh_url(Backend b, const std::string& name) {
  if (b == Backend::sqlite) {
    const std::string dir = std::string(FLEET_TEST_TMP) + "/sqlite";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/" + db_name(name) + "-" + std::to_string(::getpid()) + ".db";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    return "sqlite:" + path;
  }
  const std::string db = db_name(name);
  pqxx::connection c(admin_url());
  pqxx::nontransaction n(c);
  n.exec("DROP DATABASE IF EXISTS " + db + " WITH (FORCE)");
  n.exec("CREATE DATABASE " + db);
  return postgres_url(FLEET_PG_DIR, db);
}

void raw_sql(Backend b, const std::string& url, const std::string& sql) {
  if (b == Backend::postgres) {
    pqxx::connection c(url);
    pqxx::nontransaction n(c);
    n.exec(sql);
    return;
  }
  sqlite3* db = nullptr;
  const std::string path = url.substr(7);
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot open " + path);
  }
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  if (rc != SQLITE_OK) throw std::runtime_error(sql + ": " + msg);
}

bool pg_server(const std::string& command, const std::string& dir) {
  const std::string cmd = std::string("bash ") + FLEET_PG_SCRIPT + " " + command + " " + dir;
  return std::system(cmd.c_str()) == 0;
}

}  // namespace fleet::testing
