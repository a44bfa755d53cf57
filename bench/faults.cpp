#include "faults.h"

#include <cmath>

#include "machine/transform.h"
#include "stroke_match.h"
#include "vm/in_process_transport.h"

namespace bench {

using nlohmann::json;

ink::Ink fault_page(int strokes) {
  ink::Ink page;
  page.text = "fault page";
  for (int s = 0; s < strokes; ++s) {
    const double x0 = 20 + (s % 6) * 20.0, y0 = 30 + (s / 6) * 12.0;
    ink::Stroke st;
    // A run of small loops (a cursive "eee"): curvature everywhere, short segments.
    for (int i = 0; i <= 36; ++i) {
      const double a = i * 0.5;
      st.push_back({x0 + 0.35 * i + 1.2 * std::cos(a), y0 + 1.5 * std::sin(a), 0});
    }
    page.strokes.push_back(st);
  }
  return page;
}

FaultRun run_with_faults(const machine::Job& job, const machine::Profile& profile,
                         const vm::FaultSpec& faults, link::StreamOptions options) {
  vm::VmOptions vo;
  vo.profile = profile;
  vo.faults = faults;
  // Near the switches at power-on: homing from mid-travel would be most of the simulated time.
  vo.start_mm = {3, 3, NAN};
  vm::InProcessTransport transport(vo);
  options.pen_up_z = machine::Transform(profile).z_steps(profile.pen.up_z_mm);
  options.home = true;
  FaultRun out;
  auto observer = options.on_move;
  options.on_move = [&](long move, link::MoveEvent e) {
    if (move == 0 && e == link::MoveEvent::kDone) out.first_move_done_s = transport.now_s();
    if (observer) observer(move, e);
  };
  link::Streamer streamer(transport, options);
  try {
    streamer.connect();
    out.connected = true;
    const double t0 = transport.now_s();
    out.result = streamer.run(job, nullptr);
    out.job_time_s = transport.now_s() - t0;
    out.end_s = transport.now_s();
  } catch (const link::LinkError& e) {
    // connect() failed, or run() refused the job before sending it: it did not run.
    out.connected = false;
    out.connect_error = e.what();
  }
  // Whatever the machine still has queued (after a lost link) is drawn too: the trace is the
  // paper's.
  transport.machine().run_until_idle(600ull * 1000000);
  out.trace = transport.machine().trace();
  out.stats = transport.machine().stats();
  return out;
}

namespace {

const char* outcome_name(link::StreamResult::Outcome o) {
  using O = link::StreamResult::Outcome;
  switch (o) {
    case O::kDone:
      return "done";
    case O::kCancelled:
      return "cancelled";
    case O::kRefused:
      return "refused";
    case O::kAlarm:
      return "alarm";
    case O::kReset:
      return "reset";
    case O::kLinkLost:
      return "link lost";
  }
  return "?";
}

}  // namespace

json run_faults_bench(const machine::Profile& profile, const FaultsBenchOptions& options) {
  const machine::Job job = machine::Transform(profile).build_job(fault_page(options.strokes));
  const FaultRun ref = run_with_faults(job, profile, vm::FaultSpec{});
  if (ref.result.outcome != link::StreamResult::Outcome::kDone) {
    throw std::runtime_error("faults bench: the fault-free run failed: " + ref.result.message +
                             ref.connect_error);
  }
  json out = {{"moves_per_job", job.moves.size()},
              {"strokes_per_job", ref.trace.strokes.size()},
              {"job_time_s", ref.job_time_s},
              {"tolerance_mm", options.tolerance_mm}};

  // Byte faults: each job must finish with the reference's strokes, each once, in order.
  json rows = json::array();
  const std::vector<std::string> kinds = {"drop", "corrupt", "dup", "all"};
  for (const std::string& kind : kinds) {
    for (double rate : options.rates) {
      size_t jobs = 0, completed = 0, moves = 0, resends = 0, resyncs = 0, garbled = 0;
      size_t lost = 0, doubled = 0, extra = 0, faulted = 0, differing = 0;
      json failures = json::array();
      for (int seed = 1; seed <= options.seeds; ++seed) {
        vm::FaultSpec f;
        f.seed = static_cast<uint64_t>(seed);
        if (kind == "drop" || kind == "all") f.drop = rate;
        if (kind == "corrupt" || kind == "all") f.corrupt = rate;
        if (kind == "dup" || kind == "all") f.dup = rate;
        const FaultRun r = run_with_faults(job, profile, f);
        const StrokeMatch m = match_strokes(ref.trace, r.trace, options.tolerance_mm);
        ++jobs;
        const bool done = r.connected && r.result.outcome == link::StreamResult::Outcome::kDone;
        completed += done;
        moves += r.result.progress.done;
        resends += r.result.resends;
        resyncs += r.result.resyncs;
        garbled += r.result.garbled;
        lost += m.lost;
        doubled += m.doubled;
        extra += m.extra;
        differing += !m.same();
        faulted += r.stats.bytes_dropped + r.stats.bytes_corrupted + r.stats.bytes_duplicated;
        if (!done) {
          failures.push_back({{"spec", vm::to_string(f)},
                              {"outcome", r.connected ? outcome_name(r.result.outcome) : "connect"},
                              {"message", r.connected ? r.result.message : r.connect_error}});
        }
      }
      rows.push_back({{"fault", kind},
                      {"rate", rate},
                      {"jobs", jobs},
                      {"completed", completed},
                      {"moves_done", moves},
                      {"bytes_faulted", faulted},
                      {"resends", resends},
                      {"resyncs", resyncs},
                      {"garbled_replies", garbled},
                      {"strokes_lost", lost},
                      {"strokes_doubled", doubled},
                      {"strokes_extra", extra},
                      {"traces_differing", differing},
                      {"failures", failures}});
    }
  }
  out["byte_faults"] = rows;

  // Events mid-job: the job must stop with the right outcome and say where.
  const double mid = ref.mid_job_s();
  const std::string at = std::to_string(mid);
  json events = json::array();
  for (const std::string& spec : {"reset-at=" + at, "close-at=" + at, "switch-at=x@" + at}) {
    const FaultRun r = run_with_faults(job, profile, vm::parse_faults(spec));
    const StrokeMatch m = match_strokes(ref.trace, r.trace, options.tolerance_mm);
    events.push_back({{"spec", spec},
                      {"outcome", r.connected ? outcome_name(r.result.outcome) : "connect"},
                      {"first_undone", r.result.progress.first_undone},
                      {"message", r.connected ? r.result.message : r.connect_error},
                      {"strokes_drawn", m.drawn},
                      {"strokes_doubled", m.doubled}});
  }
  out["events"] = events;

  // A motor skipping steps: the trace shifts, and the end-of-job home check must say by how much.
  json skips = json::array();
  for (const std::string spec : {"skip=0.0002,seed=1", "skip=0.001,seed=1"}) {
    link::StreamOptions so;
    so.home_check = true;
    const FaultRun r = run_with_faults(job, profile, vm::parse_faults(spec), so);
    json slipped = json::array(), drift = json::array();
    for (int a = 0; a < 3; ++a) {
      slipped.push_back(r.stats.mechanism.axes[static_cast<size_t>(a)].slipped_steps);
      drift.push_back(r.result.home_check.drift[a]);
    }
    skips.push_back({{"spec", spec},
                     {"outcome", r.connected ? outcome_name(r.result.outcome) : "connect"},
                     {"slipped_half_steps", slipped},
                     {"check_reported", r.result.home_check.reported},
                     {"drift_steps", drift},
                     {"lost_steps", r.result.home_check.lost_steps()},
                     {"check", r.result.home_check.text()}});
  }
  out["skips"] = skips;
  return out;
}

}  // namespace bench
