// An engine that remembers the ink it last wrote. The server writes the same text again and again:
// every preview after a drawing is dragged, then Write. With the network each of those is seconds
// of sampling for ink the seed makes identical, so this keeps the last few results and answers a
// repeat from memory. A style whose files changed (engine.h: style_revision) is written again.
#pragma once
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "synth/engine.h"

namespace synth {

class CachingEngine : public Engine {
 public:
  explicit CachingEngine(std::unique_ptr<Engine> engine, size_t capacity = 16);

  std::string name() const override { return engine_->name(); }
  std::string unsupported(const std::string& text) const override {
    return engine_->unsupported(text);
  }
  std::string style_revision(const std::string& style) const override {
    return engine_->style_revision(style);
  }
  // One caller at a time writes in each of two lanes (the network already uses the cores): work
  // that can be cancelled (options.cancel set: a preview, which a newer preview supersedes) and
  // work that cannot (a write job). So a preview never waits for a job's seconds of sampling, nor
  // a job for a preview; both lanes share the one engine and its network (the engines write from
  // several threads at once; nothing is loaded twice). A remembered answer is a copy of the first,
  // and is answered at once even while another caller's text is being written (a drawing dragged
  // while a long preview is sampled does not wait for it). A cancelled write keeps nothing.
  std::vector<ink::Ink> write_lines(const std::vector<std::string>& lines,
                                    const Options& options) override;

  size_t hits() const;
  size_t misses() const;

 private:
  std::unique_ptr<Engine> engine_;
  size_t capacity_;
  std::mutex write_mu_;    // held while the engine writes a job's text: one at a time
  std::mutex preview_mu_;  // held while it writes cancellable work: one at a time
  mutable std::mutex mu_;  // the entries and counts only, never held while the engine writes
  // Most recently used first: (key, ink).
  std::list<std::pair<std::string, std::vector<ink::Ink>>> entries_;
  size_t hits_ = 0, misses_ = 0;
};

}  // namespace synth
