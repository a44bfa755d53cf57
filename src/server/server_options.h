// How `penscript serve` is set up: where it listens, its database, the machine it connects to, and
// the limits it puts on requests. Its own header so that the server and its session both include
// it without including each other.
#pragma once
#include <cstddef>
#include <string>

namespace server {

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
  // The fleet's job queue the Queue page shows (`penscript queue --queue` URLs); empty: the one
  // `penscript queue` uses by default (fleet::default_queue_url()).
  std::string queue_url;
};

}  // namespace server
