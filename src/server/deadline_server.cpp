#include "deadline_server.h"

#include <sys/socket.h>
#include <unistd.h>

#include <functional>
#include <utility>

#include "deadline_stream.h"

namespace server {

namespace {

using Clock = RequestDeadline::Clock;

// When the connection the current worker thread is about to serve was accepted. httplib hands
// the queue a task that serves one socket and says nothing else; the queue stamps it as it is
// queued, which is right after the accept, and the worker reads the stamp as the task starts.
thread_local Clock::time_point accepted_at{};

class StampingThreadPool : public httplib::ThreadPool {
 public:
  using httplib::ThreadPool::ThreadPool;
  void enqueue(std::function<void()> fn) override {
    httplib::ThreadPool::enqueue([fn = std::move(fn), queued = Clock::now()] {
      accepted_at = queued;
      fn();
    });
  }
};

}  // namespace

DeadlineServer::DeadlineServer() {
  set_worker_threads(CPPHTTPLIB_THREAD_POOL_COUNT);
}

void DeadlineServer::set_worker_threads(size_t threads) {
  new_task_queue = [threads] { return new StampingThreadPool(threads); };
}

bool DeadlineServer::process_and_close_socket(int sock) {
  const Clock::time_point accepted =
      accepted_at == Clock::time_point{} ? Clock::now() : accepted_at;
  accepted_at = Clock::time_point{};
  bool served = false;
  // After stop() the connections still queued are closed unread, as httplib's own does.
  if (svr_sock_ != INVALID_SOCKET) {
    using std::chrono::microseconds;
    using std::chrono::seconds;
    const auto per_read = seconds(read_timeout_sec_) + microseconds(read_timeout_usec_);
    const auto per_write = std::chrono::duration_cast<std::chrono::milliseconds>(
        seconds(write_timeout_sec_) + microseconds(write_timeout_usec_));
    DeadlineStream stream(sock, RequestDeadline(accepted, request_deadline_, per_read), per_write);
    bool connection_closed = false;
    served = process_request(stream, /*close_connection=*/true, connection_closed, nullptr);
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return served;
}

void DeadlineServer::widen_listen_backlog() {
  if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, SOMAXCONN);
}

}  // namespace server
