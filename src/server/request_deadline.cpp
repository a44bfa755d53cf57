#include "request_deadline.h"

#include <algorithm>

namespace server {

RequestDeadline::RequestDeadline(Clock::time_point accepted, Clock::duration whole,
                                 Clock::duration per_read)
    : deadline_(accepted + whole), per_read_(per_read) {}

RequestDeadline::Clock::duration RequestDeadline::wait_allowed(Clock::time_point now) const {
  if (now >= deadline_) return Clock::duration::zero();
  return std::min(per_read_, deadline_ - now);
}

}  // namespace server
