// Server-Sent Events: the server publishes progress, position and state; every open
// /api/events stream gets each event once. A slow or vanished browser cannot block the machine:
// each subscriber's backlog is bounded and the oldest events are dropped first.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace server {

class EventHub {
 public:
  struct Event {
    uint64_t id;
    std::string type;  // "job", "position", "status", "adapt", "styles", "error-message", ...
    std::string json;  // the data, one line of JSON
  };

  // At most `max_subscribers` streams are open at once: a new one past it ends the oldest, so
  // open streams cannot take every connection the server has (issue 21).
  void set_max_subscribers(size_t n);
  // A subscriber's id; events published after subscribe() are delivered to it.
  uint64_t subscribe();
  // False once the subscriber was ended (by a newer one past the limit, or unsubscribe) or the
  // hub closed: its stream should end.
  bool active(uint64_t subscriber) const;
  void unsubscribe(uint64_t subscriber);
  // "position", "job" and "status" are snapshots of the whole state: a new one replaces any of
  // its type still waiting for a subscriber. Every other event is delivered.
  void publish(const std::string& type, const std::string& json);
  static bool is_snapshot(const std::string& type);
  // Waits up to timeout_ms for the next event; false on timeout or when the hub closes.
  bool next(uint64_t subscriber, Event& out, int timeout_ms);
  void close();  // wakes every waiting stream so the server can shut down
  size_t subscribers() const;

 private:
  static constexpr size_t kMaxBacklog = 256;
  size_t max_subscribers_ = 8;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<uint64_t, std::deque<Event>> queues_;
  uint64_t next_subscriber_ = 1;
  uint64_t next_event_ = 1;
  bool closed_ = false;
};

}  // namespace server
