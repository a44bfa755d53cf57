#include "event_hub.h"

#include <algorithm>
#include <chrono>

namespace server {

bool EventHub::is_snapshot(const std::string& type) {
  return type == "position" || type == "job" || type == "status";
}

uint64_t EventHub::subscribe() {
  std::lock_guard<std::mutex> lock(mutex_);
  uint64_t id = next_subscriber_++;
  // Ids grow, so the map's first entry is the oldest stream.
  while (!queues_.empty() && queues_.size() >= max_subscribers_) queues_.erase(queues_.begin());
  queues_[id];
  changed_.notify_all();  // an ended stream's wait returns at once
  return id;
}

void EventHub::set_max_subscribers(size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  max_subscribers_ = n > 0 ? n : 1;
}

bool EventHub::active(uint64_t subscriber) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !closed_ && queues_.count(subscriber) > 0;
}

void EventHub::unsubscribe(uint64_t subscriber) {
  std::lock_guard<std::mutex> lock(mutex_);
  queues_.erase(subscriber);
}

void EventHub::publish(const std::string& type, const std::string& json) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Event e{next_event_++, type, json};
    const bool snapshot = is_snapshot(type);
    for (auto& [id, q] : queues_) {
      // A snapshot makes the one still waiting stale: the browser is sent only the newest. At
      // the virtual machine's speed a job publishes hundreds a second, more than a stream of
      // one event per write delivers.
      if (snapshot) {
        q.erase(std::remove_if(q.begin(), q.end(), [&](const Event& w) { return w.type == type; }),
                q.end());
      }
      q.push_back(e);
      while (q.size() > kMaxBacklog) q.pop_front();
    }
  }
  changed_.notify_all();
}

bool EventHub::next(uint64_t subscriber, Event& out, int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto ready = [&] {
    auto it = queues_.find(subscriber);
    return closed_ || it == queues_.end() || !it->second.empty();
  };
  if (!changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), ready)) return false;
  auto it = queues_.find(subscriber);
  if (closed_ || it == queues_.end() || it->second.empty()) return false;
  out = std::move(it->second.front());
  it->second.pop_front();
  return true;
}

void EventHub::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

size_t EventHub::subscribers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queues_.size();
}

}  // namespace server
