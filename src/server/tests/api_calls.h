// What the server's API tests share: a suite's server on a free port with a database of its own,
// JSON requests to it that check the status they expect, waiting for the machine to be idle, and
// a line of strokes as the browser sends them. A fixture inherits ApiCalls and says which port its
// server listens on.
#pragma once
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "server/server.h"
#include "test_token.h"

namespace server::test {

// A suite's server: the options' port, token and database are its own (the database
// /tmp/penscript-NAME-PID.db, removed when it stops); the virtual machine at 400x unless the
// options say otherwise.
inline ServerOptions suite_options() {
  ServerOptions o;
  o.vm_speed = 400;
  return o;
}

class TestServer {
 public:
  TestServer(const std::string& name, ServerOptions o)
      : database_("/tmp/penscript-" + name + "-" + std::to_string(::getpid()) + ".db") {
    remove_database();
    o.port = 0;
    o.token = kToken;
    o.database = database_;
    server_ = std::make_unique<Server>(o);
    port_ = server_->start();
  }
  ~TestServer() {
    server_.reset();
    remove_database();
  }
  int port() const { return port_; }
  const std::string& database() const { return database_; }

 private:
  void remove_database() const {
    for (const char* ext : {"", "-wal", "-shm"}) std::remove((database_ + ext).c_str());
  }
  std::string database_;
  std::unique_ptr<Server> server_;
  int port_ = 0;
};

class ApiCalls {
 protected:
  virtual ~ApiCalls() = default;
  virtual int api_port() const = 0;

  // A client that carries the token; long reads for the network's previews under the sanitizers.
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", api_port());
    authorize(c);
    c.set_read_timeout(120, 0);
    return c;
  }
  // The body as JSON (null when none came), after checking the status.
  nlohmann::json get(const std::string& path, int expect = 200) const {
    return checked("GET", path, client().Get(path), expect);
  }
  nlohmann::json post(const std::string& path, const nlohmann::json& body, int expect = 200) const {
    return checked("POST", path, client().Post(path, body.dump(), "application/json"), expect);
  }
  nlohmann::json del(const std::string& path, int expect = 200) const {
    return checked("DELETE", path, client().Delete(path), expect);
  }
  // Waits (up to 60 s) until no job, homing or jog runs; returns the status.
  nlohmann::json wait_idle() const {
    nlohmann::json s;
    for (int i = 0; i < 600; ++i) {
      s = get("/api/status");
      if (s.is_object() && !s["busy"].get<bool>()) return s;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "still busy: " << s.dump();
    return s;
  }
  nlohmann::json home() const {
    wait_idle();
    post("/api/home", nlohmann::json::object());
    return wait_idle();
  }

 private:
  static nlohmann::json checked(const char* method, const std::string& path,
                                const httplib::Result& r, int expect) {
    EXPECT_TRUE(r) << method << " " << path;
    if (!r) return nullptr;
    EXPECT_EQ(r->status, expect) << method << " " << path << ": " << r->body.substr(0, 400);
    return nlohmann::json::parse(r->body, nullptr, false);
  }
};

// Strokes as the browser sends them ([x, y, t] in mm, y down): one loop per character, 2.5 mm
// wide, an ascender to 6 mm, `points` points per character `dt_s` seconds apart, a pen lift at
// each space.
inline nlohmann::json strokes_for(const std::string& text, int points = 12, double dt_s = 0.01) {
  nlohmann::json strokes = nlohmann::json::array(), stroke = nlohmann::json::array();
  double x = 0, t = 0;
  for (char c : text) {
    if (c == ' ') {
      if (!stroke.empty()) strokes.push_back(stroke);
      stroke = nlohmann::json::array();
      x += 2.5;
      continue;
    }
    for (int i = 0; i < points; ++i) {
      const double a = static_cast<double>(i) / points;
      stroke.push_back(
          {x + a * 2.5, i == points / 2 ? -6.0 : -1.25 - 1.25 * std::cos(2 * M_PI * a), t});
      t += dt_s;
    }
    x += 2.5;
  }
  if (!stroke.empty()) strokes.push_back(stroke);
  return strokes;
}

}  // namespace server::test
