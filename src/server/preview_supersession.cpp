#include "preview_supersession.h"

#include <algorithm>

namespace server {

std::shared_ptr<synth::CancelToken> PreviewSupersession::begin(const std::string& page,
                                                               uint64_t seq) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pages_.find(page) == pages_.end() && pages_.size() >= std::max<size_t>(max_pages_, 1)) {
    auto oldest = std::min_element(pages_.begin(), pages_.end(), [](const auto& a, const auto& b) {
      return a.second.used < b.second.used;
    });
    pages_.erase(oldest);
  }
  Page& p = pages_[page];
  p.used = ++clock_;
  if (seq == 0) seq = p.newest + 1;
  if (seq <= p.newest) return nullptr;
  if (p.running) p.running->cancel();
  p.newest = seq;
  p.running = std::make_shared<synth::CancelToken>();
  return p.running;
}

}  // namespace server
