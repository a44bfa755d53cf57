// The Queue page's server side (issue 24): the fleet's job queue (src/fleet, the one `penscript
// queue` and the workers use) seen and steered from the browser: its jobs and machines, a mail
// merge added as one batch, and a person's decisions (cancel, requeue, confirm, pause). The queue
// is opened at its first use; one that cannot be opened is an error on these routes only, and is
// tried again on the next request. The routes are registered by add_queue_routes(), behind the
// same request checks as every other route (server.cpp); docs/web.md lists them.
#pragma once
#include <httplib.h>

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api_error.h"
#include "queue_merge_request.h"

namespace server {

// A merge refused whole: 400 with every problem found (the first 20), each naming the row's line
// and the column, and nothing added.
struct MergeRefused : ApiError {
  MergeRefused(const std::string& message, std::vector<std::string> list, size_t count)
      : ApiError(400, message), problems(std::move(list)), total(count) {}
  std::vector<std::string> problems;
  size_t total;
};

class QueueApi {
 public:
  // `url`: as `penscript queue --queue` takes it; empty: fleet::default_queue_url(). The merge's
  // letters must fit the bed of the profile at `profile_path` (empty: the shipped one).
  QueueApi(std::string url, std::string profile_path, QueueMergeLimits limits = {});
  ~QueueApi();
  QueueApi(const QueueApi&) = delete;
  QueueApi& operator=(const QueueApi&) = delete;

  nlohmann::json list();                          // jobs, machines, formats
  nlohmann::json merge(const nlohmann::json& b);  // {"ids": [...]}; throws MergeRefused
  // "cancel", "requeue", "confirm": 404 for an unknown job, 409 for a step its state refuses.
  nlohmann::json decide(const std::string& job_id, const std::string& action);
  // 404 for a machine the queue has never heard from.
  nlohmann::json set_paused(const std::string& machine, bool paused);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

void add_queue_routes(httplib::Server& http, QueueApi& api);

}  // namespace server
