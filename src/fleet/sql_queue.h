// The queue on any sql::Db: every operation one transaction, every state change a conditional
// UPDATE that names the state it starts from, so a stale or concurrent report can never move a
// job that has moved on; when it changes nothing, the job as it is explains the refusal.
#pragma once
#include <memory>

#include "fleet/queue.h"
#include "fleet/sql_db.h"

namespace fleet {

std::unique_ptr<Queue> make_sql_queue(std::unique_ptr<sql::Db> db);  // migrates the schema

}  // namespace fleet
