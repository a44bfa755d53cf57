// Resuming a job after the machine lost its place (a firmware reset, a pulled cable, a host
// crash): from the job and the first move not completed, the job to send after a fresh HOME.
//
// The machine homes at (0, 0, 0) with the pen up. The resumed job travels pen-up to where the first
// move not completed starts, lowers the pen there to the Z that move started at (the job's own
// compensated pen-down Z) if that move was drawn pen-down, and then sends the rest of the job
// unchanged. A move that was in progress is redone from its start: retracing part of a line is the
// only overlap; no move is skipped.
#pragma once
#include <cstddef>

#include "machine/job.h"

namespace machine {

struct ResumePlan {
  Job job;             // what to send after HOME
  size_t first = 0;    // first move of the original job not completed
  size_t prefix = 0;   // moves at the head of `job` that only bring the pen back into place
  size_t resumed = 0;  // original index of job.moves[prefix] (first, or first + 1: see below)

  // How many moves of the original job are complete once `done` moves of `job` are.
  size_t original_done(size_t done) const {
    return done < prefix ? first : resumed + (done - prefix);
  }
};

// `first` is the number of moves completed (moves complete in order), 0..job.moves.size().
// `pen_up_z` is the safe travel height in steps (Transform::z_steps(profile.pen.up_z_mm)).
// A lift in progress is finished by the travel at the safe height, which ends where the lift does:
// it is not sent again (a MOVE to where the pen already is would do nothing). Throws
// std::invalid_argument when `first` is beyond the job.
ResumePlan plan_resume(const Job& job, size_t first, int32_t pen_up_z);

}  // namespace machine
