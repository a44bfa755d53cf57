#include "server.h"

#include <httplib.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "access_token.h"
#include "adapt_job.h"
#include "api_error.h"
#include "deadline_server.h"
#include "drawing_library.h"
#include "event_hub.h"
#include "http_json.h"
#include "paths/data_dir.h"
#include "queue_api.h"
#include "request_policy.h"
#include "session.h"
#include "store.h"
#include "styles.h"

namespace server {

using nlohmann::json;

struct Server::Impl {
  ServerOptions options;
  RequestPolicy policy;
  DeadlineServer http;  // every request must arrive within 10 s of its accept
  std::unique_ptr<Store> store;
  EventHub hub;
  std::unique_ptr<Session> session;
  std::unique_ptr<AdaptJob> adapt;  // before styles, which asks it, and so destroyed after it
  std::unique_ptr<Styles> styles;
  std::unique_ptr<QueueApi> queue;  // the fleet's queue, for the Queue page
  std::thread thread;
  int bound_port = 0;

  void routes();
  void serve_static(const httplib::Request& req, httplib::Response& res);
  // An upload carries a whole drawing, JSON-escaped; every other request stays small. httplib
  // refuses bodies over the larger limit as it reads them; the handlers refuse the rest.
  size_t upload_body_limit() const { return 2 * options.max_drawing_bytes + (64u << 10); }
  size_t body_limit(const std::string& path) const {
    return path == "/api/drawings" ? std::max(options.max_body_bytes, upload_body_limit())
                                   : options.max_body_bytes;
  }
};

namespace {

std::string content_type_for(const std::string& path) {
  auto ends = [&](const char* ext) {
    std::string e = ext;
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".png")) return "image/png";
  if (ends(".json")) return "application/json";
  return "application/octet-stream";
}

}  // namespace

void Server::Impl::serve_static(const httplib::Request& req, httplib::Response& res) {
  // The start-up address carries the secret: it becomes a cookie only this server's pages send
  // (HttpOnly: no script reads it; SameSite=Strict: no other site's link or form carries it), and
  // the address is cleaned of it so it stays out of the history and the address bar.
  if (req.has_param("token")) {
    if (!same_secret(req.get_param_value("token"), policy.token)) {
      return send_error(res, 403,
                        "that is not this server's token: open the address "
                        "penscript serve printed at start");
    }
    res.set_header("Set-Cookie", token_cookie_name(policy.guard.port) + "=" + policy.token +
                                     "; Path=/; HttpOnly; SameSite=Strict");
    res.set_header("Cache-Control", "no-store");
    // Back to the same page of ours, never to "//elsewhere".
    const std::string page = safe_static_path(req.path);
    res.set_redirect(page.empty() || page == "index.html" ? "/" : "/" + page, 303);
    return;
  }
  const std::string rel = safe_static_path(req.path);
  if (rel.empty()) return send_error(res, 404, "no such file");
  std::ifstream in(options.web_root + "/" + rel, std::ios::binary);
  if (!in) return send_error(res, 404, "no such file: /" + rel);
  std::ostringstream buf;
  buf << in.rdbuf();
  res.set_content(buf.str(), content_type_for(rel));
  res.set_header("Cache-Control", "no-cache");
}

void Server::Impl::routes() {
  // Everything request_policy.h checks is decided here, before httplib reads any of the body; a
  // refusal ends the connection (one request per connection, set in the constructor).
  http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const Refusal refusal = check_request(req, policy);
    if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
    send_error(res, refusal.status, refusal.message);
    return httplib::Server::HandlerResponse::Handled;
  });
  http.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (res.body.empty()) {
      std::string what = res.status == 413 ? "the request is too large" : "request refused";
      if (res.status == 413 && req.path == "/api/drawings") {
        what = "the upload is too large: drawings may be at most " +
               std::to_string(options.max_drawing_bytes) + " bytes";
      }
      send_error(res, res.status, what);
    }
  });
  http.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const ApiError& e) {
          send_error(res, e.status, e.what(), e.line);
        } catch (const std::invalid_argument& e) {
          send_error(res, 400, e.what());
        } catch (const std::exception& e) {
          send_error(res, 500, e.what());
        } catch (...) {
          send_error(res, 500, "internal error");
        }
      });

  auto post = [this](const char* path, std::function<json(const json&)> handler) {
    http.Post(path, [this, handler](const httplib::Request& req, httplib::Response& res) {
      if (req.body.size() > body_limit(req.path)) throw ApiError(413, "the request is too large");
      send_json(res, handler(parse_body(req)));
    });
  };
  auto get = [this](const char* path, std::function<json()> handler) {
    http.Get(path, [handler](const httplib::Request&, httplib::Response& res) {
      send_json(res, handler());
    });
  };

  // The page's own script asks for the secret once (its cookie proves it opened the start-up
  // address) and sends it as a header; another site's page cannot read this answer.
  get("/api/session", [this] { return json{{"token", policy.token}}; });
  get("/api/status", [this] { return session->status(); });
  get("/api/engines", [this] { return session->engines(); });
  get("/api/ports", [this] { return json{{"ports", session->ports()}}; });
  get("/api/jobs", [this] {
    json jobs = json::array();
    for (const JobRecord& j : store->recent_jobs(20)) {
      jobs.push_back({{"id", j.id},
                      {"created", j.created},
                      {"state", j.state},
                      {"moves_total", j.moves_total},
                      {"moves_done", j.moves_done},
                      {"message", j.message}});
    }
    return json{{"jobs", jobs}};
  });
  add_style_routes(http, *styles);
  add_adapt_routes(http, *adapt);
  add_queue_routes(http, *queue);
  get("/api/drawings", [this] { return session->drawings().list(); });
  post("/api/drawings", [this](const json& b) { return session->drawings().upload(b); });
  http.Delete(R"(/api/drawings/(\d{1,18}))",
              [this](const httplib::Request& req, httplib::Response& res) {
                send_json(res, session->drawings().remove(std::stoll(req.matches[1].str())));
              });
  post("/api/preview",
       [this](const json& b) { return session->preview(styles->resolve_style(b)); });
  post("/api/write", [this](const json& b) { return session->write(styles->resolve_style(b)); });
  post("/api/job/pause", [this](const json&) { return session->pause(); });
  post("/api/job/resume", [this](const json&) { return session->resume(); });
  post("/api/job/stop", [this](const json&) { return session->stop(); });
  post("/api/interrupted/resume", [this](const json& b) { return session->resume_interrupted(b); });
  post("/api/interrupted/discard",
       [this](const json& b) { return session->discard_interrupted(b); });
  post("/api/home", [this](const json&) { return session->home(); });
  post("/api/jog", [this](const json& b) { return session->jog(b); });
  post("/api/origin", [this](const json& b) { return session->set_origin(b); });
  post("/api/motors-off", [this](const json&) { return session->motors_off(); });
  post("/api/connect", [this](const json& b) { return session->connect(b); });
  post("/api/calibrate/fit", [this](const json& b) { return session->fit_z(b); });
  post("/api/calibrate/save", [this](const json& b) { return session->save_z(b); });

  http.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    uint64_t sub = hub.subscribe();
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, sub](size_t, httplib::DataSink& sink) {
          EventHub::Event e;
          if (hub.next(sub, e, 15000)) {
            // Everything waiting goes in one write: one small write per event is one TCP round
            // trip each (Nagle's algorithm), which a busy job outpaces.
            std::string msg;
            do {
              msg += "id: " + std::to_string(e.id) + "\nevent: " + e.type + "\ndata: " + e.json +
                     "\n\n";
            } while (msg.size() < 65536 && hub.next(sub, e, 0));
            return sink.write(msg.data(), msg.size());
          }
          // A comment line keeps the connection alive and notices a browser that went away.
          static const char ping[] = ": ping\n\n";
          if (!http.is_running() || !hub.active(sub)) return false;
          return sink.write(ping, sizeof ping - 1);
        },
        [this, sub](bool) { hub.unsubscribe(sub); });
  });
  http.Get(R"(/.*)",
           [this](const httplib::Request& req, httplib::Response& res) { serve_static(req, res); });
}

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  if (impl_->options.web_root.empty()) impl_->options.web_root = paths::data_dir() + "/web";
  impl_->store = std::make_unique<Store>(impl_->options.database);
  impl_->session = std::make_unique<Session>(impl_->options, *impl_->store, impl_->hub);
  impl_->adapt = std::make_unique<AdaptJob>(*impl_->store, impl_->hub);
  impl_->styles = std::make_unique<Styles>(
      *impl_->store, impl_->hub,
      [a = impl_->adapt.get()](const std::string& s) { return a->adapted(s); });
  QueueMergeLimits merge_limits;
  merge_limits.max_template_chars = impl_->options.max_text_chars;
  impl_->queue = std::make_unique<QueueApi>(impl_->options.queue_url, impl_->options.profile_path,
                                            merge_limits);
  Impl& d = *impl_;
  d.hub.set_max_subscribers(d.options.max_event_streams);
  d.policy.token = d.options.token.empty() ? make_access_token() : d.options.token;
  d.policy.max_body_bytes = d.options.max_body_bytes;
  d.policy.max_upload_bytes = d.upload_body_limit();
  d.policy.upload_too_large = "the upload is too large: drawings may be at most " +
                              std::to_string(d.options.max_drawing_bytes) + " bytes";
  d.http.set_payload_max_length(std::max(d.options.max_body_bytes, d.upload_body_limit()));
  // One request per connection: a refused request's unread body can never be taken for the next
  // request (request smuggling). Connections on 127.0.0.1 cost next to nothing to open again.
  d.http.set_keep_alive_max_count(1);
  d.http.set_read_timeout(d.options.socket_timeout_s, 0);
  d.http.set_write_timeout(d.options.socket_timeout_s, 0);
  d.http.set_worker_threads(d.options.worker_threads);
  d.http.set_default_headers({
      {"Content-Security-Policy", "default-src 'self'; frame-ancestors 'none'"},
      {"X-Content-Type-Options", "nosniff"},
      {"X-Frame-Options", "DENY"},
      {"Referrer-Policy", "no-referrer"},
  });
  d.routes();
}

Server::~Server() {
  stop();
}

int Server::start() {
  Impl& d = *impl_;
  if (d.options.port == 0) {
    d.bound_port = d.http.bind_to_any_port(d.options.bind_host);
  } else {
    d.bound_port = d.http.bind_to_port(d.options.bind_host, d.options.port) ? d.options.port : -1;
  }
  if (d.bound_port <= 0) {
    throw std::runtime_error("cannot listen on " + d.options.bind_host + ":" +
                             std::to_string(d.options.port) +
                             " (is another penscript serve running?)");
  }
  d.policy.guard = GuardConfig{d.options.bind_host, d.bound_port};
  d.session->start();
  d.http.widen_listen_backlog();
  d.thread = std::thread([&d] { d.http.listen_after_bind(); });
  return d.bound_port;
}

void Server::run() {
  start();
  if (impl_->thread.joinable()) impl_->thread.join();
}

const std::string& Server::token() const {
  return impl_->policy.token;
}

std::string Server::url() const {
  const std::string& host = impl_->options.bind_host;
  const bool any = host == "0.0.0.0" || host == "::";
  return "http://" + (any ? std::string("localhost") : host) + ":" +
         std::to_string(impl_->bound_port) + "/?token=" + impl_->policy.token;
}

void Server::stop() {
  Impl& d = *impl_;
  d.hub.close();
  // The machine first: a running job is stopped with the pen lifted even if a request handler
  // is still busy (the HTTP threads are joined after).
  if (d.session) d.session->shutdown();
  if (d.http.is_running()) d.http.stop();
  if (d.thread.joinable()) d.thread.join();
}

}  // namespace server
