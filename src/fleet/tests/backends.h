// The two stores the queue's tests run on, each test with a fresh, empty queue of its own: an
// SQLite file in the build tree, or a database of its own on the PostgreSQL server that the CTest
// fixture starts (pg_server.sh; its folder is FLEET_PG_DIR).
#pragma once
#include <ostream>
#include <string>

namespace fleet::testing {

enum class Backend { sqlite, postgres };

std::string backend_name(Backend b);
// So that test names read "GetParam() = sqlite".
void PrintTo(Backend b, std::ostream* os);

// True when the fixture's server answers; otherwise `why` says what is missing.
bool postgres_available(std::string& why);
// True when tests whose tool is missing must fail instead of being skipped.
bool tools_required();

// A URL naming a new empty queue (the database not yet created for SQLite, an empty database on
// PostgreSQL) for the test `name`.
std::string fresh_url(Backend b, const std::string& name);

// Runs SQL on the queue's database directly, around the queue (to plant a foreign table).
void raw_sql(Backend b, const std::string& url, const std::string& sql);

// The PostgreSQL URL of the server in `dir` (started by pg_server.sh), database `db`.
std::string postgres_url(const std::string& dir, const std::string& db);

// Runs pg_server.sh COMMAND DIR; false when it failed.
bool pg_server(const std::string& command, const std::string& dir);

}  // namespace fleet::testing
