// cpp-httplib's server with a whole-request deadline (request_deadline.h) on every connection,
// counted from its accept, so that clients trickling their requests on more connections than
// there are workers delay another request by at most about the deadline (issue 21): a worker
// holding a trickler gets it back at the trickler's deadline, and a trickler that queued for a
// worker past its deadline is dropped as soon as it gets one, after reading what it had sent.
// Serves one request per connection (the server's rule against request smuggling).
#pragma once
#include <httplib.h>

#include <chrono>
#include <cstddef>

namespace server {

class DeadlineServer : public httplib::Server {
 public:
  DeadlineServer();

  // Connections served at once (httplib's worker threads).
  void set_worker_threads(size_t threads);
  // The time from accepting a connection by which its request must have arrived in full.
  void set_request_deadline(std::chrono::milliseconds deadline) { request_deadline_ = deadline; }
  // After bind_to_port(): lets the kernel hold SOMAXCONN connections waiting to be accepted instead
  // of cpp-httplib's 5, so that a crowd of slow clients is accepted (and its deadlines start) at
  // once rather than over seconds of SYN retries.
  void widen_listen_backlog();

 private:
  bool process_and_close_socket(int sock) override;

  std::chrono::milliseconds request_deadline_{10000};
};

}  // namespace server
