// `penscript serve`: a local HTTP server that owns the machine connection and serves the browser
// UI from web/, the way OctoPrint and cncjs do. JSON API under /api, Server-Sent Events at
// /api/events, static files for everything else.
#pragma once
#include <memory>
#include <string>

#include "http_guard.h"
#include "server_options.h"

namespace server {

class Session;
class Store;
class EventHub;

class Server {
 public:
  explicit Server(ServerOptions options);
  ~Server();
  // Binds and serves in a background thread; returns the port it listens on. Throws on failure.
  int start();
  void stop();
  // Serves in the calling thread until stop() (from a signal handler's thread, say).
  void run();
  // The secret every API request must carry, and the address to open (with ?token=); valid
  // after start().
  const std::string& token() const;
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace server
