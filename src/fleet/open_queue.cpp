// Which store a queue URL names.
#include <cstdlib>

#include "fleet/queue.h"
#include "fleet/sql_db.h"
#include "fleet/sql_queue.h"
#include "paths/user_data.h"

namespace fleet {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string default_queue_path() {
  const std::optional<std::string> dir = paths::user_data_dir();
  if (!dir) throw QueueError("queue: neither XDG_DATA_HOME nor HOME is set");
  return *dir + "/queue.db";
}

std::string default_queue_url() {
  const char* env = std::getenv("PENSCRIPT_QUEUE");
  if (env && *env) return env;
  return "sqlite:" + default_queue_path();
}

std::unique_ptr<Queue> open_queue(const std::string& url) {
  if (starts_with(url, "sqlite:")) {
    std::string path = url.substr(7);
    if (starts_with(path, "//")) path = path.substr(2);  // sqlite:///abs/path, as SQLAlchemy writes
    if (path.empty()) path = default_queue_path();
    return make_sql_queue(sql::open_sqlite(path));
  }
  if (starts_with(url, "postgresql://") || starts_with(url, "postgres://"))
    return make_sql_queue(sql::open_postgres(url));
  throw QueueError("queue: unknown queue URL '" + url +
                   "': use sqlite:PATH or postgresql://USER@HOST/DATABASE");
}

}  // namespace fleet
