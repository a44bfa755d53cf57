#include "progress_writer.h"

#include <algorithm>

namespace journal {

ProgressWriter::ProgressWriter(Journal& journal, int64_t id, size_t page, const machine::Job& job,
                               PageProgress start, double flush_every_s)
    : journal_(journal),
      id_(id),
      page_(page),
      now_(start),
      written_(start),
      every_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(flush_every_s))),
      last_(std::chrono::steady_clock::now()) {
  now_.total = written_.total = job.moves.size();
  ends_stroke_.reserve(job.moves.size());
  for (const machine::Move& m : job.moves)
    ends_stroke_.push_back(m.kind == machine::MoveKind::kLift);
}

ProgressWriter::~ProgressWriter() {
  try {
    flush();
  } catch (const std::exception&) {
    // The journal keeps the last batch written; a resume then redoes a little more.
  }
}

void ProgressWriter::sent(size_t moves) {
  now_.sent = std::max(now_.sent, std::min(moves, now_.total));
  maybe_flush();
}

void ProgressWriter::accepted(size_t moves) {
  now_.accepted = std::max(now_.accepted, std::min(moves, now_.total));
  now_.sent = std::max(now_.sent, now_.accepted);
  maybe_flush();
}

void ProgressWriter::done(size_t moves) {
  const size_t before = now_.done;
  now_.done = std::max(now_.done, std::min(moves, now_.total));
  now_.accepted = std::max(now_.accepted, now_.done);
  now_.sent = std::max(now_.sent, now_.accepted);
  bool stroke_finished = false;
  for (size_t i = before; i < now_.done && !stroke_finished; ++i) stroke_finished = ends_stroke_[i];
  if (stroke_finished || now_.done == now_.total) {
    flush();
  } else {
    maybe_flush();
  }
}

void ProgressWriter::maybe_flush() {
  if (std::chrono::steady_clock::now() - last_ >= every_) flush();
}

void ProgressWriter::flush() {
  last_ = std::chrono::steady_clock::now();
  if (now_.sent == written_.sent && now_.accepted == written_.accepted &&
      now_.done == written_.done) {
    return;
  }
  journal_.save_progress(id_, page_, now_);
  written_ = now_;
  ++writes_;
}

}  // namespace journal
