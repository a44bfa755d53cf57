// The job's numbered lines (the integrity layer of docs/protocol.md), from the oldest the firmware
// may still ask for to the newest made: a RESEND is answered from here, by number. Each line is a
// queued command (HOME or one move of the job); the text is made again when it is sent, so a
// long job costs a few bytes per line in flight, not per line of the job.
#pragma once
#include <deque>
#include <stdexcept>
#include <string>

namespace penscript::link {

class LineLog {
 public:
  enum class Kind { kHome, kMove };
  struct Entry {
    Kind kind;
    long move;  // index into the job for kMove, -1 for kHome
  };

  // Empty; the next line added gets `first_number`.
  void reset(long first_number) {
    entries_.clear();
    first_ = first_number;
  }
  long add(Kind kind, long move) {
    entries_.push_back({kind, move});
    return end() - 1;
  }
  long first() const { return first_; }                                     // oldest kept
  long end() const { return first_ + static_cast<long>(entries_.size()); }  // one past the newest
  bool has(long number) const { return number >= first_ && number < end(); }
  const Entry& at(long number) const {
    if (!has(number)) throw std::out_of_range("line " + std::to_string(number) + " not kept");
    return entries_[static_cast<size_t>(number - first_)];
  }
  // Forgets the lines before `number` (finished: the firmware can no longer ask for them).
  void drop_before(long number) {
    while (!entries_.empty() && first_ < number) {
      entries_.pop_front();
      ++first_;
    }
  }
  size_t size() const { return entries_.size(); }

 private:
  std::deque<Entry> entries_;
  long first_ = 1;
};

}  // namespace penscript::link
