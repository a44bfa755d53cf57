// Work an engine may be asked to stop: a preview the person has already replaced by typing one
// more character is seconds of network sampling nobody will see. The caller keeps a CancelToken,
// hands the engine a pointer to it (Options::cancel) and may cancel() from any thread; the engine
// looks at it once per unit of work (the network: each sampling step of each line; the font
// engine: each line) and then throws Cancelled instead of returning ink. Without a token the
// engines do exactly what they did: one null check per step.
#pragma once
#include <atomic>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace synth {

// The work was stopped by its CancelToken; nothing it wrote is returned or remembered.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled before it finished") {}
};

class CancelToken {
 public:
  // `budget`: how many looks the work may take before it counts as cancelled (a work budget in
  // sampling steps or font lines, summed over threads; tests use it to stop at a known step).
  explicit CancelToken(uint64_t budget = std::numeric_limits<uint64_t>::max()) : budget_(budget) {}
  CancelToken(const CancelToken&) = delete;
  CancelToken& operator=(const CancelToken&) = delete;

  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  // For the engines: one look, counted. True once cancel() was called or the budget is spent.
  bool stop() const {
    const uint64_t looked = looks_.fetch_add(1, std::memory_order_relaxed) + 1;
    return cancelled_.load(std::memory_order_relaxed) || looked > budget_;
  }
  // Whether cancel() was called (does not count as a look).
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  // How many times the work looked: how far it got before it stopped.
  uint64_t looks() const { return looks_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
  mutable std::atomic<uint64_t> looks_{0};
  const uint64_t budget_;
};

// Throws Cancelled when `token` (may be null: never) says stop.
inline void stop_if_cancelled(const CancelToken* token) {
  if (token && token->stop()) throw Cancelled();
}

}  // namespace synth
