#include "vm_run.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "machine/transform.h"
#include "vm/in_process_transport.h"

namespace bench {

VmRun run_on_vm(const machine::Job& job, const machine::Profile& profile,
                const VmRunOptions& options) {
  vm::VmOptions vo;
  vo.profile = profile;
  vo.compensate_backlash = options.compensate_backlash;
  vm::InProcessTransport transport(vo);
  link::StreamOptions so;
  so.pen_up_z = machine::Transform(profile).z_steps(profile.pen.up_z_mm);
  link::Streamer streamer(transport, so);
  streamer.connect();
  // Homing first, as a job of its own, so that the page's time starts at its first move.
  streamer.options().home = true;
  const link::StreamResult homed = streamer.run(machine::Job{}, nullptr);
  if (homed.outcome != link::StreamResult::Outcome::kDone) {
    throw std::runtime_error("virtual machine: homing failed: " + homed.message);
  }
  transport.machine().clear_trace();
  transport.machine().clear_junctions();
  streamer.options().home = false;
  const double t0 = transport.now_s();
  const link::StreamResult r = streamer.run(job, nullptr);
  if (r.outcome != link::StreamResult::Outcome::kDone) {
    throw std::runtime_error("virtual machine: the job did not finish: " + r.message);
  }
  VmRun out;
  out.job_time_s = transport.now_s() - t0;
  out.trace = transport.machine().trace();
  out.underruns = r.progress.underruns;
  out.max_in_flight = r.max_in_flight;
  out.moves = job.moves.size();
  const vm::VmStats stats = transport.machine().stats();
  out.min_travel_clearance_mm = stats.mechanism.min_travel_clearance_mm;
  out.junctions = stats.junctions;
  return out;
}

LowerBound lower_bound(const machine::Job& job, const machine::Profile& profile) {
  LowerBound b;
  int32_t at[3] = {0, 0, 0};  // the job starts homed
  for (const machine::Move& m : job.moves) {
    const int32_t to[3] = {m.x, m.y, m.z};
    double t = 0;
    for (int a = 0; a < 3; ++a) {
      t = std::max(t, std::fabs(static_cast<double>(to[a] - at[a])) / profile.axes[a].max_rate);
      at[a] = to[a];
    }
    b.total_s += t;
    switch (m.kind) {
      case machine::MoveKind::kDraw:
        b.draw_s += t;
        break;
      case machine::MoveKind::kTravel:
        b.travel_s += t;
        break;
      default:
        b.z_s += t;
        break;
    }
  }
  return b;
}

}  // namespace bench
