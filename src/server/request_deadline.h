// How long a connection may still wait for the rest of its request (issue 21). cpp-httplib times
// out each read, not the request: a client sending a header byte every few seconds holds a worker
// for as long as it likes, and one queued behind busy workers waits for a worker before any
// timeout starts. So the whole request (line, headers and body) must arrive within a deadline
// counted from when its connection was accepted; the time a handler then takes is not counted.
#pragma once
#include <chrono>

namespace server {

class RequestDeadline {
 public:
  using Clock = std::chrono::steady_clock;

  // `whole`: the request's deadline after `accepted`; `per_read`: the longest one read waits.
  RequestDeadline(Clock::time_point accepted, Clock::duration whole, Clock::duration per_read);

  // How long the next read may wait for bytes at `now`: the per-read timeout, cut to what is left
  // of the deadline, zero once it has passed. Zero still reads what has already arrived, so a
  // request sent whole while its connection queued for a worker is served however long it queued.
  Clock::duration wait_allowed(Clock::time_point now) const;

 private:
  Clock::time_point deadline_;
  Clock::duration per_read_;
};

}  // namespace server
