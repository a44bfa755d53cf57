#include "resume.h"

#include <stdexcept>
#include <string>

namespace machine {

ResumePlan plan_resume(const Job& job, size_t first, int32_t pen_up_z) {
  if (first > job.moves.size()) {
    throw std::invalid_argument("resume: move " + std::to_string(first) + " is beyond the job's " +
                                std::to_string(job.moves.size()) + " moves");
  }
  ResumePlan plan;
  plan.first = first;
  plan.resumed = first;
  plan.job.strokes = job.strokes;
  for (int a = 0; a < 3; ++a) plan.job.steps_per_mm[a] = job.steps_per_mm[a];
  for (int a = 0; a < 2; ++a) plan.job.page_offset_mm[a] = job.page_offset_mm[a];
  std::vector<Move>& out = plan.job.moves;

  // Nothing done yet, or the next move is a pen-up travel (which starts from anywhere): after HOME
  // the rest of the job is sent as it is.
  if (first > 0 && first < job.moves.size() && job.moves[first].kind != MoveKind::kTravel) {
    const Move& start = job.moves[first - 1];  // where the move not completed starts
    const Move& next = job.moves[first];
    out.push_back(Move{start.x, start.y, pen_up_z, MoveKind::kTravel, next.stroke});
    // The pen was on the paper when a draw (or the lift ending it) began; a lowering starts pen-up.
    if (next.kind == MoveKind::kDraw) {
      out.push_back(Move{start.x, start.y, start.z, MoveKind::kLower, next.stroke});
    } else if (next.kind == MoveKind::kLift) {
      plan.resumed = first + 1;  // the travel above already went where the lift goes
    }
  }
  plan.prefix = out.size();
  out.insert(out.end(), job.moves.begin() + static_cast<std::ptrdiff_t>(plan.resumed),
             job.moves.end());
  return plan;
}

}  // namespace machine
