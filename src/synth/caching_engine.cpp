#include "synth/caching_engine.h"

#include <cstdio>

namespace synth {
namespace {

// Every input that changes the ink, each field length-prefixed so that no two inputs share a key.
std::string cache_key(const std::vector<std::string>& lines, const Options& o,
                      const std::string& revision) {
  auto field = [](std::string& key, const std::string& s) {
    key += std::to_string(s.size());
    key += ':';
    key += s;
  };
  char numbers[128];
  std::snprintf(numbers, sizeof numbers, "%.17g %.17g %.17g %llu", o.x_height_mm, o.bias,
                o.temperature, static_cast<unsigned long long>(o.seed));
  std::string key;
  field(key, numbers);
  field(key, o.style);
  field(key, o.writer + " " + std::to_string(o.writer_seed));
  field(key, revision);
  for (const std::string& line : lines) field(key, line);
  return key;
}

}  // namespace

CachingEngine::CachingEngine(std::unique_ptr<Engine> engine, size_t capacity)
    : engine_(std::move(engine)), capacity_(capacity == 0 ? 1 : capacity) {}

std::vector<ink::Ink> CachingEngine::write_lines(const std::vector<std::string>& lines,
                                                 const Options& options) {
  const std::string key = cache_key(lines, options, engine_->style_revision(options.style));
  auto remembered = [&](std::vector<ink::Ink>& out) {  // mu_ held
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->first != key) continue;
      entries_.splice(entries_.begin(), entries_, it);
      ++hits_;
      out = entries_.front().second;
      return true;
    }
    return false;
  };
  std::vector<ink::Ink> ink;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (remembered(ink)) return ink;
  }
  std::lock_guard<std::mutex> writing(options.cancel ? preview_mu_ : write_mu_);
  // Superseded while it waited for its lane: nothing to write.
  stop_if_cancelled(options.cancel);
  {
    // Written by the caller this one waited for?
    std::lock_guard<std::mutex> lock(mu_);
    if (remembered(ink)) return ink;
    ++misses_;
  }
  ink = engine_->write_lines(lines, options);  // may throw: nothing kept
  std::lock_guard<std::mutex> lock(mu_);
  entries_.emplace_front(key, ink);
  if (entries_.size() > capacity_) entries_.pop_back();
  return ink;
}

size_t CachingEngine::hits() const {
  std::lock_guard<std::mutex> lock(mu_);
  return hits_;
}

size_t CachingEngine::misses() const {
  std::lock_guard<std::mutex> lock(mu_);
  return misses_;
}

}  // namespace synth
