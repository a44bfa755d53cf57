#include "faults_wall.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "faults.h"
#include "link/serial_port.h"
#include "machine/transform.h"
#include "stroke_match.h"
#include "vm/pty_server.h"

namespace bench {

using nlohmann::json;

namespace {

double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Sets `flag` after `seconds` unless disarmed first: the cap on one job's wall time.
class Alarm {
 public:
  Alarm(std::atomic<bool>& flag, double seconds)
      : thread_([this, &flag, seconds] {
          std::unique_lock<std::mutex> lock(mu_);
          if (!cv_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return off_; }))
            flag = true;
        }) {}
  ~Alarm() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      off_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool off_ = false;
  std::thread thread_;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

WallRun run_on_pty(const machine::Job& job, const machine::Profile& profile,
                   const vm::FaultSpec& faults, double speed, double max_wall_s) {
  vm::VmOptions vo;
  vo.profile = profile;
  vo.faults = faults;
  vo.start_mm = {3, 3, NAN};  // as run_with_faults: homing from near the switches
  vm::PtyServer server(vo, speed);
  WallRun out;
  try {
    link::SerialPort port(server.start());
    link::StreamOptions so;
    so.pen_up_z = machine::Transform(profile).z_steps(profile.pen.up_z_mm);
    so.home = true;
    // A capped job stops like any other; on a line this noisy an old streamer could take the
    // default two minutes to give up on it.
    so.stop_timeout_s = 10;
    link::Streamer streamer(port, so);
    streamer.connect();
    out.connected = true;
    std::atomic<bool> cancel{false};
    const uint64_t sim0 = server.with_machine([](vm::VirtualMachine& m) { return m.now_us(); });
    const double wall0 = wall_now_s();
    {
      Alarm alarm(cancel, max_wall_s);
      out.result = streamer.run(job, nullptr, &cancel);
    }
    out.wall_s = wall_now_s() - wall0;
    out.machine_s = 1e-6 * static_cast<double>(server.with_machine([](vm::VirtualMachine& m) {
                      return m.now_us();
                    }) - sim0);
    out.capped = cancel.load();
  } catch (const std::exception& e) {  // LinkError, PtyError
    out.error = e.what();
  }
  server.stop();
  out.trace = server.trace();
  const vm::VmStats st = server.stats();
  out.bytes_faulted = st.bytes_dropped + st.bytes_corrupted + st.bytes_duplicated;
  return out;
}

json run_faults_wall_bench(const machine::Profile& profile, const WallBenchOptions& options) {
  const machine::Job job = machine::Transform(profile).build_job(fault_page(options.strokes));
  // The reference drawing from the in-process VM (simulated time, no waiting to distort it).
  const FaultRun ref = run_with_faults(job, profile, vm::FaultSpec{});
  std::vector<double> rates = {0};
  rates.insert(rates.end(), options.rates.begin(), options.rates.end());
  std::vector<json> runs(rates.size(), json::array());
  // Per round, each rate's figures as ratios to that round's fault-free run.
  std::vector<std::vector<double>> wall(rates.size()), machine(rates.size());
  std::vector<std::vector<double>> wall_ratio(rates.size()), machine_ratio(rates.size());
  // Side by side: each round runs every rate once, so a burst of load on this computer falls on
  // one round rather than on one rate.
  for (int seed = 1; seed <= options.seeds; ++seed) {
    double clean_wall = NAN, clean_machine = NAN;
    for (size_t k = 0; k < rates.size(); ++k) {
      vm::FaultSpec f;
      f.seed = static_cast<uint64_t>(seed);
      f.drop = f.corrupt = f.dup = rates[k];
      const WallRun r = run_on_pty(job, profile, f, options.speed, options.max_wall_s);
      const StrokeMatch m = match_strokes(ref.trace, r.trace, options.tolerance_mm);
      const bool done = r.connected && r.result.outcome == link::StreamResult::Outcome::kDone;
      if (k == 0 && done) {
        clean_wall = r.wall_s;
        clean_machine = r.machine_s;
      }
      if (done) {
        wall[k].push_back(r.wall_s);
        machine[k].push_back(r.machine_s);
      }
      // A capped job is no figure, but its ratio is a lower bound: kept, and flagged per run.
      if (std::isfinite(clean_wall) && (done || r.capped)) {
        wall_ratio[k].push_back(r.wall_s / clean_wall);
        machine_ratio[k].push_back(r.machine_s / clean_machine);
      }
      runs[k].push_back({{"seed", seed},
                         {"done", done},
                         {"capped", r.capped},
                         {"error", r.connected ? (done ? "" : r.result.message) : r.error},
                         {"wall_s", r.wall_s},
                         {"machine_s", r.machine_s},
                         {"wall_ratio", r.wall_s / clean_wall},
                         {"machine_ratio", r.machine_s / clean_machine},
                         {"moves_done", r.result.progress.done},
                         {"bytes_faulted", r.bytes_faulted},
                         {"resends", r.result.resends},
                         {"resyncs", r.result.resyncs},
                         {"garbled_replies", r.result.garbled},
                         {"underruns", r.result.progress.underruns},
                         {"strokes_lost", done ? m.lost : 0},
                         {"strokes_doubled", m.doubled},
                         {"strokes_extra", m.extra},
                         {"trace_same", m.same()}});
    }
  }
  json rows = json::array();
  for (size_t k = 0; k < rates.size(); ++k) {
    rows.push_back({{"rate_each", rates[k]},
                    {"jobs_done", wall[k].size()},
                    {"median_wall_s", median(wall[k])},
                    {"median_machine_s", median(machine[k])},
                    // Medians of the per-round ratios to the fault-free run of the same round.
                    {"wall_ratio", median(wall_ratio[k])},
                    {"machine_ratio", median(machine_ratio[k])},
                    {"runs", runs[k]}});
  }
  return {{"moves_per_job", job.moves.size()},
          {"strokes_per_job", ref.trace.strokes.size()},
          {"speed", options.speed},
          {"simulated_job_time_s", ref.job_time_s},
          {"rates", rows}};
}

}  // namespace bench
