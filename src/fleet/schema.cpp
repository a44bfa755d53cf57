#include "fleet/schema.h"

#include <algorithm>
#include <string>
#include <vector>

#include "fleet/queue.h"

namespace fleet {
namespace {

// Version n's statements are kMigrations[n - 1]; {id} is the dialect's auto-increment key.
// A new version appends its own list; the lists already released never change.
const std::vector<std::vector<std::string>> kMigrations = {
    {
        "CREATE TABLE queue_meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
        "CREATE TABLE queue_batches (id {id}, created_ms BIGINT NOT NULL)",
        "CREATE TABLE queue_jobs ("
        " id {id},"
        " batch_id BIGINT NOT NULL REFERENCES queue_batches (id),"
        " title TEXT NOT NULL,"
        " document TEXT NOT NULL,"
        " seed BIGINT NOT NULL,"
        " state TEXT NOT NULL CHECK (state IN ('waiting', 'claimed', 'writing', 'done', 'failed',"
        "  'needs_attention', 'cancelled')),"
        " machine TEXT,"
        " moves_done BIGINT NOT NULL DEFAULT 0,"
        " moves_total BIGINT NOT NULL DEFAULT 0,"
        " resume_point TEXT,"
        " error TEXT,"
        " created_ms BIGINT NOT NULL,"
        " updated_ms BIGINT NOT NULL,"
        " claimed_ms BIGINT,"
        " started_ms BIGINT,"
        " finished_ms BIGINT)",
        "CREATE INDEX queue_jobs_by_state ON queue_jobs (state, id)",
        "CREATE INDEX queue_jobs_by_machine ON queue_jobs (machine, state)",
        "CREATE TABLE queue_machines ("
        " name TEXT PRIMARY KEY,"
        " paused INTEGER NOT NULL DEFAULT 0,"
        " offline INTEGER NOT NULL DEFAULT 0,"
        " last_heartbeat_ms BIGINT NOT NULL)",
    },
};

std::string with_dialect(std::string sql, const sql::Dialect& d) {
  const std::string token = "{id}";
  for (size_t at = sql.find(token); at != std::string::npos; at = sql.find(token, at))
    sql.replace(at, token.size(), d.id_column);
  return sql;
}

}  // namespace

void migrate(sql::Db& db) {
  static_assert(kQueueSchemaVersion >= 1);
  const sql::Dialect& d = db.dialect();
  db.transact(true, [&](sql::Tx& tx) {
    if (!d.migration_lock.empty()) tx.exec(d.migration_lock);
    std::vector<std::string> tables;
    for (const sql::Row& r : tx.exec(d.list_tables)) tables.push_back(r.at(0).value_or(""));
    const bool has_meta = std::find(tables.begin(), tables.end(), "queue_meta") != tables.end();
    if (!has_meta && !tables.empty()) {
      std::sort(tables.begin(), tables.end());
      std::string names;
      for (size_t i = 0; i < tables.size() && i < 5; ++i) names += (i ? ", " : "") + tables[i];
      if (tables.size() > 5) names += ", ...";
      throw QueueError("queue: " + db.describe() +
                       " is not a penscript queue: it holds other tables (" + names +
                       "); give the queue a database of its own");
    }
    int version = 0;
    if (has_meta) {
      const sql::Rows rows = tx.exec("SELECT value FROM queue_meta WHERE key = 'schema_version'");
      if (rows.empty() || !rows[0].at(0))
        throw QueueError("queue: " + db.describe() + " has no queue schema version");
      try {
        version = std::stoi(*rows[0][0]);
      } catch (const std::exception&) {
        throw QueueError("queue: " + db.describe() + " has a malformed schema version '" +
                         *rows[0][0] + "'");
      }
    }
    if (version > kQueueSchemaVersion)
      throw QueueError("queue: " + db.describe() + " has queue schema version " +
                       std::to_string(version) + ", newer than this penscript knows (" +
                       std::to_string(kQueueSchemaVersion) + "): update penscript");
    if (version == kQueueSchemaVersion) return;
    for (int v = version + 1; v <= kQueueSchemaVersion; ++v)
      for (const std::string& s : kMigrations[static_cast<size_t>(v - 1)])
        tx.exec(with_dialect(s, d));
    tx.exec(
        "INSERT INTO queue_meta (key, value) VALUES ('schema_version', $1) "
        "ON CONFLICT (key) DO UPDATE SET value = excluded.value",
        {std::to_string(kQueueSchemaVersion)});
  });
}

}  // namespace fleet
