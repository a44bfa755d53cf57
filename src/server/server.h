// `penscript serve`: a local HTTP server that owns the machine connection and serves the browser
// UI from web/, the way OctoPrint and cncjs do. JSON API under /api, Server-Sent Events at
// /api/events, static files for everything else.
#pragma once
#include <memory>
#include <string>

#include "http_guard.h"

namespace server {

class Session;
class Store;
class EventHub;

struct ServerOptions {
  std::string bind_host = "127.0.0.1";
  int port = 8080;       // 0: pick a free port (tests)
  std::string web_root;  // the UI folder; default <data_dir>/web
  std::string database = "penscript.db";
  std::string serial_port;              // empty: attach the virtual machine
  double vm_speed = 20;                 // the virtual machine's speed-up
  std::string profile_path;             // empty: the shipped default profile
  size_t max_body_bytes = 1 << 20;      // larger requests are refused with 413
  size_t max_text_chars = 20000;        // longer texts are refused with 413
  size_t max_drawing_bytes = 4u << 20;  // an uploaded SVG or G-code file; larger: 413
  // The secret every API request carries (docs/web.md, "Security"); empty: a new random one
  // each launch, which is what `penscript serve` does. Tests set their own.
  std::string token;
  size_t max_event_streams = 8;  // a new /api/events stream past this ends the oldest
  // Connections served at once. More than the event streams and a browser's six connections,
  // so that slow or stuck clients leave room for Stop, Pause and the status.
  size_t worker_threads = 48;
  int socket_timeout_s = 5;  // a client silent this long mid-request is dropped
};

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
