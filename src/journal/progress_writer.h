// Keeps a page's progress in the journal while it streams, without a transaction per move: the
// counts are held in memory and written when a stroke has been completed (so a crash cannot make a
// resume draw a whole finished stroke again) or when `flush_every_s` has passed since the last
// write, and on flush(). Counts are in moves of the page's original job.
#pragma once
#include <chrono>
#include <cstdint>
#include <vector>

#include "journal/journal.h"

namespace journal {

class ProgressWriter {
 public:
  ProgressWriter(Journal& journal, int64_t id, size_t page, const machine::Job& job,
                 PageProgress start = {}, double flush_every_s = 0.25);
  ~ProgressWriter();  // flushes; an error then is swallowed (the journal only lags behind)
  ProgressWriter(const ProgressWriter&) = delete;
  ProgressWriter& operator=(const ProgressWriter&) = delete;

  void sent(size_t moves);
  void accepted(size_t moves);
  void done(size_t moves);
  void flush();  // writes now if anything changed since the last write
  const PageProgress& progress() const { return now_; }
  size_t writes() const { return writes_; }

 private:
  void maybe_flush();
  Journal& journal_;
  int64_t id_;
  size_t page_;
  std::vector<bool> ends_stroke_;  // move i is a lift: once done, its stroke is on paper
  PageProgress now_, written_;
  std::chrono::steady_clock::duration every_;
  std::chrono::steady_clock::time_point last_;
  size_t writes_ = 0;
};

}  // namespace journal
