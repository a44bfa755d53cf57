// An httplib::Stream over an accepted socket whose reads keep to a RequestDeadline: each read
// waits at most what is left of the request's deadline, so headers or a body trickled a byte at a
// time fail the request (httplib answers 400 and closes) instead of holding a worker. Writes, the
// answer and an event stream's events, keep the plain per-write timeout: the deadline is over once
// the request has been read, which is before any handler runs.
#pragma once
#include <httplib.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "request_deadline.h"

namespace server {

class DeadlineStream : public httplib::Stream {
 public:
  using Now = std::function<RequestDeadline::Clock::time_point()>;

  // Does not own `sock`. `now` is the clock the deadline is measured on (tests pass their own).
  DeadlineStream(int sock, RequestDeadline deadline, std::chrono::milliseconds write_timeout,
                 Now now = RequestDeadline::Clock::now);

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  using httplib::Stream::write;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  int socket() const override { return sock_; }

 private:
  int sock_;
  RequestDeadline deadline_;
  std::chrono::milliseconds write_timeout_;
  Now now_;
  // httplib reads the request line and headers a byte at a time: one recv fills this instead.
  std::vector<char> buffer_;
  size_t buffer_start_ = 0, buffer_end_ = 0;
};

}  // namespace server
