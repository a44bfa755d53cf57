#include "long_run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "journal/journal.h"
#include "journal/progress_writer.h"
#include "link/streamer.h"
#include "machine/job_time.h"
#include "machine/transform.h"
#include "pages.h"
#include "text/layout.h"
#include "vm/in_process_transport.h"

namespace bench {

using nlohmann::json;

size_t resident_kib() {
  std::ifstream statm("/proc/self/statm");
  size_t total = 0, resident = 0;
  if (!(statm >> total >> resident)) return 0;
  return resident * static_cast<size_t>(::sysconf(_SC_PAGESIZE)) / 1024;
}

std::string long_page_text(int k) {
  std::vector<std::string> words;
  std::istringstream in(page_text());
  for (std::string w; in >> w;) words.push_back(w);
  const size_t shift = (static_cast<size_t>(k) * 17) % words.size();
  std::string text = "Page " + std::to_string(k + 1) + ".";
  for (size_t i = 0; i < words.size(); ++i) text += " " + words[(i + shift) % words.size()];
  return text;
}

namespace {

constexpr double kA5Width = 148, kA5Height = 210, kMargin = 12;

// The first A5 page of `text`, laid out as `penscript write --page A5 --margin 12` lays it out.
ink::Ink lay_out_page(synth::Engine& engine, const std::string& text, const synth::Options& o) {
  text::LayoutOptions lo;
  lo.page.width_mm = kA5Width;
  lo.page.height_mm = kA5Height;
  lo.page.margin_top_mm = lo.page.margin_right_mm = lo.page.margin_bottom_mm =
      lo.page.margin_left_mm = kMargin;
  const text::Layout layout = text::lay_out(text, engine, o, lo);
  if (layout.pages.empty()) throw std::runtime_error("the layout produced no page");
  return layout.pages.front().ink;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

json run_long(const machine::Profile& profile, const LongRunOptions& options) {
  if (options.pages < 1) throw std::invalid_argument("long run: at least one page");
  const auto wall0 = std::chrono::steady_clock::now();
  std::unique_ptr<synth::Engine> engine = synth::make_engine(options.engine);
  const machine::Transform transform(profile);

  // Every page is made before anything is sent and journaled in one job, as `penscript write`
  // does; the jobs are what the run must hold, so they are in memory before the first sample.
  std::vector<machine::Job> jobs;
  std::vector<size_t> strokes_intended;
  for (int k = 0; k < options.pages; ++k) {
    const ink::Ink page = lay_out_page(*engine, long_page_text(k), options.synth);
    strokes_intended.push_back(page.strokes.size());
    jobs.push_back(transform.build_job(page));
  }
  const double make_s = seconds_since(wall0);
  journal::Journal journal(options.journal_path.empty() ? ":memory:" : options.journal_path);
  const int64_t id = journal.begin(json{{"command", "penscript bench long"}}.dump(),
                                   machine::profile_to_json(profile), jobs);

  vm::VmOptions vo;
  vo.profile = profile;
  vm::InProcessTransport transport(vo);
  link::StreamOptions so;
  so.pen_up_z = transform.z_steps(profile.pen.up_z_mm);
  link::Streamer streamer(transport, so);
  streamer.connect();

  json pages = json::array();
  size_t moves = 0, underruns = 0, resends = 0;
  double sim_total_s = 0;
  const size_t rss_start_kib = resident_kib();
  for (int k = 0; k < options.pages; ++k) {
    const machine::Job& job = jobs[static_cast<size_t>(k)];
    const auto t0 = std::chrono::steady_clock::now();
    const double sim0 = transport.now_s();
    journal::ProgressWriter progress(journal, id, static_cast<size_t>(k), job);
    link::StreamOptions& po = streamer.options();
    po.home = k == 0;  // one homing for the document, as penscript write
    po.move_time_s = machine::move_times_s(job, profile);
    po.on_move = [&](long move, link::MoveEvent e) {
      const size_t n = static_cast<size_t>(move) + 1;
      if (e == link::MoveEvent::kSent) progress.sent(n);
      if (e == link::MoveEvent::kAccepted) progress.accepted(n);
      if (e == link::MoveEvent::kDone) progress.done(n);
    };
    transport.machine().clear_trace();  // a fresh sheet
    const link::StreamResult r = streamer.run(job, nullptr);
    po.on_move = nullptr;
    progress.flush();
    if (r.outcome != link::StreamResult::Outcome::kDone) {
      throw std::runtime_error("long run: page " + std::to_string(k + 1) +
                               " did not finish: " + r.message);
    }
    const size_t drawn = transport.machine().trace().strokes.size();
    const double sim_s = transport.now_s() - sim0;
    moves += job.moves.size();
    underruns += r.progress.underruns;
    resends += r.resends;
    sim_total_s += sim_s;
    json row = {{"page", k + 1},
                {"moves", job.moves.size()},
                {"strokes_intended", strokes_intended[static_cast<size_t>(k)]},
                {"strokes_drawn", drawn},
                {"machine_s", sim_s},
                {"wall_s", seconds_since(t0)},
                {"underruns", r.progress.underruns},
                {"rss_kib", resident_kib()}};
    if (options.on_page) options.on_page(row);
    pages.push_back(row);
  }
  journal.set_state(id, journal::kDone);

  const long first = pages.front()["rss_kib"].get<long>();
  const long last = pages.back()["rss_kib"].get<long>();
  long lo = first, hi = first;
  for (const json& p : pages) {
    lo = std::min(lo, p["rss_kib"].get<long>());
    hi = std::max(hi, p["rss_kib"].get<long>());
  }
  return {{"pages", pages},
          {"page_count", options.pages},
          {"engine", engine->name()},
          {"moves", moves},
          {"underruns", underruns},
          {"resends", resends},
          {"machine_s", sim_total_s},
          {"make_s", make_s},
          {"wall_s", seconds_since(wall0)},
          {"rss_before_first_page_kib", rss_start_kib},
          {"rss_first_page_kib", first},
          {"rss_last_page_kib", last},
          {"rss_growth_first_to_last_kib", last - first},
          {"rss_range_kib", hi - lo}};
}

}  // namespace bench
