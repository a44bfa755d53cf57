#include "queue_api.h"

#include <algorithm>
#include <mutex>

#include "api_error.h"
#include "fleet/queue.h"
#include "fleet/queue_view.h"
#include "http_json.h"
#include "machine/profile.h"
#include "synth/engine.h"
#include "text/page_format.h"

namespace server {

using nlohmann::json;

struct QueueApi::Impl {
  std::string url;
  std::string profile_path;
  QueueMergeLimits limits;
  // One queue connection, one request on it at a time (an SQLite or PostgreSQL connection is not
  // shared between threads).
  std::mutex mu;
  std::unique_ptr<fleet::Queue> queue;

  // Under `mu`. Tried again on every request until it opens, so a database started after the
  // server is found without a restart.
  fleet::Queue& open() {
    if (!queue) {
      try {
        queue = fleet::open_queue(url);
      } catch (const std::exception& e) {
        throw ApiError(503, std::string("the queue cannot be opened: ") + e.what());
      }
    }
    return *queue;
  }
};

namespace {

// Ids are whole numbers of at most 18 digits (they fit an int64); anything longer names no job.
int64_t job_id(const std::string& digits) {
  if (digits.empty() || digits.size() > 18 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw ApiError(404, "no job " + digits.substr(0, 30));
  return std::stoll(digits);
}

json format_list() {
  json formats = json::array();
  for (const std::string& name : text::page_format_names()) {
    const text::PageFormat f = text::page_format(name);
    formats.push_back({{"name", f.name}, {"description", f.description}, {"envelope", f.envelope}});
  }
  return formats;
}

}  // namespace

QueueApi::QueueApi(std::string url, std::string profile_path, QueueMergeLimits limits)
    : impl_(std::make_unique<Impl>()) {
  impl_->url = url.empty() ? fleet::default_queue_url() : std::move(url);
  impl_->profile_path = std::move(profile_path);
  impl_->limits = limits;
}

QueueApi::~QueueApi() = default;

json QueueApi::list() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  fleet::Queue& q = impl_->open();
  try {
    json out = fleet::to_json(q.jobs(), q.machines(), q.now_ms());
    out["formats"] = format_list();
    out["default_format"] = "card-a6";
    return out;
  } catch (const fleet::QueueError& e) {
    throw ApiError(503, e.what());
  }
}

json QueueApi::merge(const json& body) {
  const QueueMergeRequest r = parse_queue_merge(body, impl_->limits);
  const machine::Profile profile = impl_->profile_path.empty()
                                       ? machine::default_profile()
                                       : machine::load_profile(impl_->profile_path);
  // The letters are written (and so checked) before the queue is locked: a long merge does not
  // hold up the page's refreshes or a worker's pause.
  std::vector<fleet::NewJob> jobs;
  try {
    const std::unique_ptr<synth::Engine> engine = synth::make_engine(r.engine);
    jobs = fleet::merge_jobs(r.texts, r.options, *engine, profile, r.csv_limits);
  } catch (const merge::MergeError& e) {
    throw MergeRefused(e.what(), e.problems, e.total);
  }
  std::lock_guard<std::mutex> lock(impl_->mu);
  fleet::Queue& q = impl_->open();
  try {
    return {{"ids", q.add_batch(jobs)}};
  } catch (const fleet::QueueError& e) {
    throw ApiError(503, std::string("nothing was added: ") + e.what());
  }
}

json QueueApi::decide(const std::string& id_text, const std::string& action) {
  const int64_t id = job_id(id_text);
  std::lock_guard<std::mutex> lock(impl_->mu);
  fleet::Queue& q = impl_->open();
  try {
    q.job(id);
  } catch (const fleet::QueueError&) {
    throw ApiError(404, "no job " + std::to_string(id));
  }
  try {
    if (action == "cancel") {
      q.cancel(id);
    } else if (action == "requeue") {
      q.requeue(id);
    } else if (action == "confirm") {
      q.confirm(id);
    } else {
      throw ApiError(404, "no such action: " + action);
    }
    const fleet::Job j = q.job(id);
    return {{"id", j.id}, {"state", fleet::to_string(j.state)}};
  } catch (const fleet::QueueError& e) {
    throw ApiError(409, e.what());
  }
}

json QueueApi::set_paused(const std::string& machine, bool paused) {
  if (machine.empty() || machine.size() > 100 ||
      std::any_of(machine.begin(), machine.end(),
                  [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
    throw ApiError(400, "a machine's name is 1 to 100 characters, none of them control characters");
  std::lock_guard<std::mutex> lock(impl_->mu);
  fleet::Queue& q = impl_->open();
  try {
    const std::vector<fleet::Machine> machines = q.machines();
    const bool known = std::any_of(machines.begin(), machines.end(),
                                   [&](const fleet::Machine& m) { return m.name == machine; });
    if (!known) throw ApiError(404, "no machine " + machine + " in the queue");
    if (paused)
      q.pause(machine);
    else
      q.unpause(machine);
    for (const fleet::Machine& m : q.machines())
      if (m.name == machine) return {{"name", m.name}, {"state", fleet::to_string(m.state)}};
    throw ApiError(404, "no machine " + machine + " in the queue");
  } catch (const fleet::QueueError& e) {
    throw ApiError(409, e.what());
  }
}

void add_queue_routes(httplib::Server& http, QueueApi& api) {
  http.Get("/api/queue",
           [&api](const httplib::Request&, httplib::Response& res) { send_json(res, api.list()); });
  http.Post("/api/queue/merge", [&api](const httplib::Request& req, httplib::Response& res) {
    try {
      send_json(res, api.merge(parse_body(req)));
    } catch (const MergeRefused& e) {
      send_json(res, {{"error", e.what()}, {"problems", e.problems}, {"total", e.total}}, 400);
    }
  });
  // Any run of digits reaches the handler, which answers 404 for one too long to be an id (not
  // "no route", and never a failed conversion).
  http.Post(R"(/api/queue/jobs/([0-9]+)/(cancel|requeue|confirm))",
            [&api](const httplib::Request& req, httplib::Response& res) {
              parse_body(req);
              send_json(res, api.decide(req.matches[1].str(), req.matches[2].str()));
            });
  http.Post(R"(/api/queue/machines/([^/]+)/(pause|unpause))",
            [&api](const httplib::Request& req, httplib::Response& res) {
              parse_body(req);
              send_json(res, api.set_paused(req.matches[1].str(), req.matches[2] == "pause"));
            });
}

}  // namespace server
