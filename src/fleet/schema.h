// The queue's tables, the same on SQLite and PostgreSQL, created or migrated on open. The version
// lives in the queue_meta table; a database that has other tables but no queue_meta, or a newer
// version than this build knows, is refused rather than written into.
#pragma once
#include "fleet/sql_db.h"

namespace fleet {

constexpr int kQueueSchemaVersion = 1;

void migrate(sql::Db& db);  // throws QueueError

}  // namespace fleet
