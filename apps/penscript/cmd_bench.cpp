// penscript bench precision|speed|synth|backlash|shaping|faults|long|startup: the paper's
// measurements on the virtual machine (simulated time), each against its baseline in the same run;
// faults is issue 10's: one job streamed under each injected fault, compared stroke by stroke with
// the clean run; startup is issue 22's: wall time and peak memory of starting the commands.
// Results as JSON (with --json: one object on the last line) and SVG plots in --out.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/backlash.h"
#include "bench/drawing_precision.h"
#include "bench/faults.h"
#include "bench/faults_wall.h"
#include "bench/long_run.h"
#include "bench/precision.h"
#include "bench/shaping_bench.h"
#include "bench/speed.h"
#include "bench/startup.h"
#include "bench/svg_canvas.h"
#include "bench/synth_bench.h"
#include "command.h"
#include "engine_options.h"
#include "machine/profile.h"

namespace {

// The benchmarks write with the font engine unless told: their figures are the font engine's.
app::EngineArgs font_engine() {
  app::EngineArgs e;
  e.engine = "font";
  return e;
}

struct BenchArgs {
  std::string which;
  bool json = false, tiny = false;
  std::string profile_file, out_dir = "out/bench", shaping = "none";
  app::EngineArgs engine = font_engine();  // --engine, --seed, --x-height
  std::string drawing, order = "greedy";   // precision: a drawing instead of handwriting
  size_t lines = 10;
  int repeats = 3;
  double pen_up_z = -1;              // < 0: the profile's pen.up_z_mm
  int pages = 20;                    // long: pages of the document
  bool compensate_backlash = false;  // speed: the firmware takes up the profile's backlash
  bool no_ramp = false;              // speed: every lift straight to the up height
  bool repeats_given = false;        // startup runs 11 times unless --repeats says otherwise
  std::string program;               // startup: the penscript to measure ("" = this one)
  bool wall = false;                 // faults: on the wall clock, over a pseudo-terminal
  double vm_speed = 200;             // faults --wall: the served VM's speed, times real time
};

void make_dir(const std::string& dir) {
  std::string partial;
  for (size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      if (!partial.empty()) ::mkdir(partial.c_str(), 0755);
    }
    if (i < dir.size()) partial += dir[i];
  }
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw std::runtime_error("cannot create the output folder " + dir);
  }
}

// A few lines a person reads; the full JSON is in DIR/bench-<which>.json.
void print_summary(const std::string& which, const nlohmann::json& j) {
  auto num = [&](const char* key) { return j.contains(key) ? j[key].get<double>() : -1.0; };
  if (which == "precision" && j.contains("drawing")) {
    std::printf(
        "precision (%s, order %s): max %.3f mm, p99 %.3f mm without compensation; "
        "max %.3f mm, p99 %.3f mm with it; pen-up travel %.0f mm -> %.0f mm\n",
        j["drawing"].get<std::string>().c_str(), j["order"].get<std::string>().c_str(),
        num("max_deviation_mm"), num("p99_deviation_mm"), num("compensated_max_deviation_mm"),
        num("compensated_p99_deviation_mm"), num("pen_up_before_mm"), num("pen_up_after_mm"));
    std::printf("worst: %s\n", j["worst"].dump().c_str());
  } else if (which == "precision") {
    std::printf(
        "precision (%s, %zu lines): max %.3f mm, p99 %.3f mm without compensation; "
        "max %.3f mm, p99 %.3f mm with it\n",
        j["engine"].get<std::string>().c_str(), j["lines"].get<size_t>(), num("max_deviation_mm"),
        num("p99_deviation_mm"), num("compensated_max_deviation_mm"),
        num("compensated_p99_deviation_mm"));
    std::printf("worst: %s\n", j["worst"].dump().c_str());
  } else if (which == "speed") {
    std::printf(
        "max speed %.0f mm/min (profile %.0f); page %.0f s look-ahead, %.0f s stop-and-go "
        "(%.2fx), lower bound %.0f s (%.2fx of it), %d underruns\n",
        num("max_speed_mm_min"), num("profile_max_speed_mm_min"), num("page_time_s"),
        num("stop_and_go_page_time_s"), num("speedup_vs_stop_and_go"), num("lower_bound_s"),
        num("ratio_to_lower_bound"), j["underruns"].get<int>());
    std::printf(
        "the paper's machine on the same text (unshaped, full lifts, stop-and-go): %.0f s, "
        "%.2fx the look-ahead page's time\n",
        num("paper_page_time_s"), num("speedup_vs_paper"));
    const nlohmann::json& jn = j["junctions"];
    std::printf(
        "junctions (%s rule): %d, %d at rest (%d pen touches/leaves paper, %d lift/drop to "
        "travel, %d backlash take-up, %d other); largest axis rate jump %.0f steps/s\n",
        j["junction_rule"].get<std::string>().c_str(), jn["junctions"].get<int>(),
        jn["at_rest"].get<int>(), jn["at_rest_pen_touches_or_leaves_paper"].get<int>(),
        jn["at_rest_lift_to_travel_or_travel_to_drop"].get<int>(),
        jn["at_rest_backlash_takeup"].get<int>(), jn["at_rest_other"].get<int>(),
        num("max_rate_jump_steps_s"));
  } else if (which == "backlash") {
    for (const char* a : {"x", "y"}) {
      const auto& ax = j["axes"][a];
      std::printf("%s: measured %.4f mm (profile %.4f), with compensation %.4f mm\n", a,
                  ax["measured_backlash_mm"].get<double>(), ax["profile_backlash_mm"].get<double>(),
                  ax["compensated_residual_mm"].get<double>());
    }
  } else if (which == "synth") {
    for (auto& [name, e] : j["engines"].items()) {
      if (e.contains("error")) {
        std::printf("%s: %s\n", name.c_str(), e["error"].get<std::string>().c_str());
      } else {
        std::printf("%s: %.3f ms/char (line), %.3f ms/char (page)\n", name.c_str(),
                    e["ms_per_char_line"].get<double>(), e["ms_per_char_page"].get<double>());
      }
    }
  } else if (which == "faults") {
    std::printf("one job: %zu moves, %zu strokes; strokes lost / doubled / extra per fault:\n",
                j["moves_per_job"].get<size_t>(), j["strokes_per_job"].get<size_t>());
    for (const auto& r : j["byte_faults"]) {
      std::printf(
          "%-8s %.3f: %zu/%zu jobs done, %7zu moves, %5zu resends, %4zu resyncs, "
          "%4zu damaged replies, strokes %zu / %zu / %zu, %zu traces differing\n",
          r["fault"].get<std::string>().c_str(), r["rate"].get<double>(),
          r["completed"].get<size_t>(), r["jobs"].get<size_t>(), r["moves_done"].get<size_t>(),
          r["resends"].get<size_t>(), r["resyncs"].get<size_t>(),
          r["garbled_replies"].get<size_t>(), r["strokes_lost"].get<size_t>(),
          r["strokes_doubled"].get<size_t>(), r["strokes_extra"].get<size_t>(),
          r["traces_differing"].get<size_t>());
    }
    for (const auto& e : j["events"]) {
      std::printf("%s: %s, %s\n", e["spec"].get<std::string>().c_str(),
                  e["outcome"].get<std::string>().c_str(), e["message"].get<std::string>().c_str());
    }
    for (const auto& e : j["skips"]) {
      std::printf("%s: %s, home check: %s\n", e["spec"].get<std::string>().c_str(),
                  e["outcome"].get<std::string>().c_str(), e["check"].get<std::string>().c_str());
    }
  } else if (which == "faults-wall") {
    std::printf("one job: %zu moves, %zu strokes, at %gx real time over a pseudo-terminal:\n",
                j["moves_per_job"].get<size_t>(), j["strokes_per_job"].get<size_t>(),
                j["speed"].get<double>());
    // A rate where no job finished has no medians (null in the JSON).
    auto fig = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; };
    for (const auto& r : j["rates"]) {
      size_t lost = 0, doubled = 0, capped = 0;
      for (const auto& run : r["runs"]) {
        lost += run["strokes_lost"].get<size_t>();
        doubled += run["strokes_doubled"].get<size_t>();
        capped += run["capped"].get<bool>();
      }
      std::printf(
          "%.3f of each fault: %zu/%zu jobs done (%zu capped), wall %.2f s (%.2fx), machine "
          "%.1f s (%.2fx), strokes lost %zu, doubled %zu\n",
          r["rate_each"].get<double>(), r["jobs_done"].get<size_t>(), r["runs"].size(), capped,
          fig(r["median_wall_s"]), fig(r["wall_ratio"]), fig(r["median_machine_s"]),
          fig(r["machine_ratio"]), lost, doubled);
    }
  } else if (which == "long") {
    std::printf(
        "%d pages, %zu moves, %.0f s of machine time in %.0f s; resident memory %ld KiB after "
        "page 1, %ld KiB after page %d (growth %+ld KiB, range %ld KiB); %zu underruns\n",
        j["page_count"].get<int>(), j["moves"].get<size_t>(), num("machine_s"), num("wall_s"),
        j["rss_first_page_kib"].get<long>(), j["rss_last_page_kib"].get<long>(),
        j["page_count"].get<int>(), j["rss_growth_first_to_last_kib"].get<long>(),
        j["rss_range_kib"].get<long>(), j["underruns"].get<size_t>());
  } else if (which == "startup") {
    std::printf("%s, median of %d runs (target: under %.0f ms and %.0f MB)\n",
                j["program"].get<std::string>().c_str(), j["runs"].get<int>(),
                j["target_ms"].get<double>(), j["target_mb"].get<double>());
    for (const auto& c : j["commands"]) {
      std::printf("%-20s %8.1f ms wall (%.1f-%.1f) %7.1f ms CPU %7.1f MB%s\n",
                  c["name"].get<std::string>().c_str(), c["median_ms"].get<double>(),
                  c["min_ms"].get<double>(), c["max_ms"].get<double>(),
                  c["median_cpu_ms"].get<double>(), c["median_max_rss_mb"].get<double>(),
                  c["within_target"].get<bool>() ? "" : "  over the target");
    }
  } else if (which == "shaping") {
    for (const auto& v : j["variants"]) {
      std::printf(
          "%-26s page %7.1f s (%.3fx)  bound %.2fx  moves %6zu  travel %5.0f mm  max dev %.3f "
          "mm\n",
          v["name"].get<std::string>().c_str(), v["page_time_s"].get<double>(),
          v["page_time_ratio"].get<double>(), v["ratio_to_lower_bound"].get<double>(),
          v["moves"].get<size_t>(), v["travel_mm"].get<double>(),
          v["compensated_max_deviation_mm"].get<double>());
      if (v.contains("speedup_vs_stop_and_go")) {
        std::printf("%-26s stop-and-go on the same job %7.1f s: %.2fx\n", "",
                    v["stop_and_go_page_time_s"].get<double>(),
                    v["speedup_vs_stop_and_go"].get<double>());
      }
    }
  }
}

int run_bench(const BenchArgs& a) {
  machine::Profile profile =
      a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);
  if (a.pen_up_z >= 0) {
    // The same check as a profile's: the pen must travel clear of the paper at the screws.
    if (a.pen_up_z >= profile.pen.contact_z_mm) {
      throw std::invalid_argument("--pen-up-z " + std::to_string(a.pen_up_z) +
                                  " mm: must be above the contact height " +
                                  std::to_string(profile.pen.contact_z_mm) + " mm (smaller Z)");
    }
    profile.pen.up_z_mm = a.pen_up_z;
  }
  make_dir(a.out_dir);
  const synth::Options so = app::engine_options(a.engine);
  nlohmann::json j;
  if (!a.drawing.empty() && a.which != "precision") {
    throw std::invalid_argument("--drawing is for bench precision");
  }
  if (a.which == "precision" && !a.drawing.empty()) {
    bench::DrawingPrecisionOptions o;
    o.file = a.drawing;
    o.order = plot::order_from_string(a.order);
    j = bench::run_drawing_precision(profile, o);
  } else if (a.which == "precision") {
    bench::PrecisionOptions o;
    o.engine = a.engine.engine;
    o.synth = so;
    o.lines = a.lines;
    o.shaping = bench::shaping_from_name(a.shaping, profile);
    o.out_dir = a.out_dir;
    j = bench::run_precision(profile, o);
  } else if (a.which == "speed") {
    bench::SpeedOptions o;
    o.engine = a.engine.engine;
    o.synth = so;
    o.tiny = a.tiny;
    o.shaping = bench::shaping_from_name(a.shaping, profile);
    o.compensate_backlash = a.compensate_backlash;
    o.ramp_travel = !a.no_ramp;
    o.out_dir = a.out_dir;
    j = bench::run_speed(profile, o);
  } else if (a.which == "synth") {
    bench::SynthOptions o;
    o.synth = so;
    o.repeats = a.repeats;
    o.tiny = a.tiny;
    o.out_dir = a.out_dir;
    j = bench::run_synth(o);
  } else if (a.which == "backlash") {
    bench::BacklashOptions o;
    o.out_dir = a.out_dir;
    j = bench::run_backlash(profile, o);
  } else if (a.which == "shaping") {
    bench::ShapingBenchOptions o;
    o.engine = a.engine.engine;
    o.synth = so;
    o.tiny = a.tiny;
    j = bench::run_shaping(profile, o);
  } else if (a.which == "long") {
    bench::LongRunOptions o;
    o.pages = a.pages;
    o.engine = a.engine.engine;
    o.synth = so;
    o.journal_path = a.out_dir + "/bench-long-journal.db";
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((o.journal_path + suffix).c_str());
    o.on_page = [](const nlohmann::json& p) {
      std::fprintf(stderr, "page %d: %zu moves, %.0f s machine, %.1f s wall, %zu KiB resident\n",
                   p["page"].get<int>(), p["moves"].get<size_t>(), p["machine_s"].get<double>(),
                   p["wall_s"].get<double>(), p["rss_kib"].get<size_t>());
    };
    j = bench::run_long(profile, o);
  } else if (a.which == "startup") {
    bench::StartupOptions o;
    o.program =
        a.program.empty() ? std::filesystem::read_symlink("/proc/self/exe").string() : a.program;
    if (a.repeats_given) o.runs = a.repeats;
    o.out_dir = a.out_dir;
    j = bench::run_startup(o);
  } else if (a.which == "faults" && a.wall) {
    bench::WallBenchOptions o;
    o.seeds = a.repeats;
    o.speed = a.vm_speed;
    if (a.tiny) {
      o.rates = {0.001};
      o.seeds = 1;
      o.strokes = 3;
    }
    j = bench::run_faults_wall_bench(profile, o);
  } else if (a.which == "faults") {
    bench::FaultsBenchOptions o;
    o.seeds = a.repeats;
    if (a.tiny) {
      o.rates = {0.01};
      o.seeds = 1;
      o.strokes = 3;
    }
    j = bench::run_faults_bench(profile, o);
  } else {
    throw std::invalid_argument(
        "unknown benchmark '" + a.which +
        "': precision, speed, synth, backlash, shaping, faults, long or startup");
  }
  j["profile"] = profile.name;
  const std::string name = a.which == "faults" && a.wall ? "faults-wall" : a.which;
  const std::string path =
      a.out_dir + "/bench-" + name + (a.drawing.empty() ? "" : "-drawing") + ".json";
  bench::write_text_file(path, j.dump(2) + "\n");
  if (a.json) {
    std::cout << j.dump() << std::endl;
  } else {
    print_summary(name, j);
    std::printf("full results: %s\n", path.c_str());
  }
  return 0;
}

const app::CommandRegistration kBench{app::Command{
    "bench",
    "measure precision, speed, synthesis, shaping, backlash and fault tolerance on the virtual "
    "machine",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<BenchArgs>();
      sub.add_option("which", a->which,
                     "precision, speed, synth, backlash, shaping, faults, long or startup")
          ->required()
          ->check(CLI::IsMember(
              {"precision", "speed", "synth", "backlash", "shaping", "faults", "long", "startup"}));
      sub.add_flag("--json", a->json, "print the results as one JSON object on the last line");
      sub.add_option("--profile", a->profile_file,
                     "machine profile JSON (default: profiles/default.json)");
      sub.add_option("--out", a->out_dir, "folder for the JSON results and SVG plots")
          ->capture_default_str();
      app::add_engine_options(sub, a->engine,
                              app::kEngineName | app::kEngineSeed | app::kEngineXHeight);
      sub.add_option("--shaping", a->shaping, "job shaping: none, simplify, order or all")
          ->capture_default_str();
      sub.add_option("--drawing", a->drawing,
                     "precision: an SVG or G-code file instead of handwriting (placed as "
                     "`penscript plot FILE` places it)")
          ->check(CLI::ExistingFile);
      sub.add_option("--order", a->order, "precision --drawing: stroke order: greedy, 2opt, none")
          ->capture_default_str()
          ->check(CLI::IsMember({"greedy", "2opt", "none"}));
      sub.add_option("--lines", a->lines, "precision: how many lines (1-10)")
          ->capture_default_str()
          ->check(CLI::Range(1, 10));
      sub.add_option("--repeats", a->repeats,
                     "synth: runs per engine (the median is reported); faults: jobs per fault "
                     "and rate (seeds 1..N); startup: runs per command (default 11)")
          ->capture_default_str()
          ->check(CLI::Range(1, 100))
          ->each([a](const std::string&) { a->repeats_given = true; });
      sub.add_option("--program", a->program,
                     "startup: the penscript to measure (default: this one), e.g. an older build")
          ->check(CLI::ExistingFile);
      sub.add_option("--pen-up-z", a->pen_up_z,
                     "pen-up Z in mm instead of the profile's pen.up_z_mm (a lower pen lift)")
          ->check(CLI::Range(0.0, 100.0));
      sub.add_option("--pages", a->pages, "long: pages of the document streamed")
          ->capture_default_str()
          ->check(CLI::Range(1, 1000));
      sub.add_flag("--tiny", a->tiny, "one short line instead of a page (a quick check)");
      sub.add_flag("--compensate-backlash", a->compensate_backlash,
                   "speed: the firmware takes up the profile's backlash on the page runs");
      sub.add_flag("--no-ramp", a->no_ramp,
                   "speed: every lift goes straight to the up height (no ramped travel)");
      sub.add_flag("--wall", a->wall,
                   "faults: on the wall clock, the VM served on a pseudo-terminal: wall and "
                   "machine time at 0.1 % and 1 % of each fault against fault-free");
      sub.add_option("--vm-speed", a->vm_speed,
                     "faults --wall: virtual machine speed, times real "
                     "time")
          ->capture_default_str()
          ->check(CLI::Range(1.0, 2000.0));
      return [a] { return run_bench(*a); };
    }}};

}  // namespace
