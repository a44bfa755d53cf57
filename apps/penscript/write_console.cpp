#include "write_console.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "link/posix_io.h"

namespace app {

std::string clock_text(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

void print_connected(const link::MachineInfo& info) {
  std::fprintf(
      stderr, "connected: penscript %s, queue %ld, the profile's settings set%s\n",
      info.version.empty() ? "(running, no banner)" : info.version.c_str(), info.capacity,
      info.max_x >= 0 ? "" : " (no LIMITS: the travel was checked against the profile only)");
}

void print_page_plan(const pipeline::PageJob& page, size_t lines, size_t pages) {
  const machine::JobSummary s = page.job.summary();
  std::fprintf(stderr,
               "page %zu/%zu: %zu lines, %zu strokes, %zu moves, %.1f mm pen-down, %.1f mm travel, "
               "about %s on the machine (rest-to-rest estimate)\n",
               page.page + 1, pages, lines, s.strokes, s.moves, s.pen_down_mm, s.travel_mm,
               clock_text(page.estimate_s).c_str());
}

bool confirm_homing(int64_t job) {
  std::fprintf(stderr,
               "the machine will home first (pen up, then to its switches): clear its way, leave "
               "the paper where it is, and press Enter (Ctrl-D gives up) ");
  std::string line;
  if (std::getline(std::cin, line)) return true;
  std::fprintf(stderr, "\nnot resumed; job %lld stays in the journal\n",
               static_cast<long long>(job));
  return false;
}

std::string WriteConsole::before_page(const pipeline::PageJob& page) {
  if (!ask_for_sheets) return {};
  std::fprintf(stderr, "page %zu/%zu: put in a fresh sheet and press Enter (Ctrl-D to stop) ",
               page.page + 1, pages_);
  std::string line;
  if (!std::getline(std::cin, line))
    return "no fresh sheet for page " + std::to_string(page.page + 1);
  return {};
}

void WriteConsole::page_started(size_t, const pipeline::PageJob& page, const machine::ResumePlan&) {
  tty_ = posix_io::is_terminal(2);
  last_ = -1;
  decile_ = -1;
  if (machine_clock_s) page_start_s_ = machine_clock_s();
  if (page.first == 0) return;
  const machine::Job& job = page.job;
  const machine::Move& from = job.moves[page.first - 1];  // where the next move starts
  std::fprintf(stderr,
               "page %zu/%zu: continuing at move %zu of %zu (stroke %d of %zu): pen-up to "
               "(%.1f, %.1f) mm, then the rest\n",
               page.page + 1, pages_, page.first + 1, job.moves.size(),
               job.moves[page.first].stroke + 1, job.strokes, job.page_x_mm(from),
               job.page_y_mm(from));
}

// A bar redrawn in place on a terminal; plain lines every 10 % (or 30 s) otherwise.
void WriteConsole::progress(const pipeline::PageProgress& pp) {
  const link::Progress& p = pp.link;
  const size_t page = pp.page.page;
  const double frac = p.total ? static_cast<double>(p.done) / p.total : 1.0;
  if (tty_) {
    if (p.elapsed_s - last_ < 0.1 && p.done != p.total) return;
    last_ = p.elapsed_s;
    const int width = 24, filled = static_cast<int>(frac * width);
    std::fprintf(
        stderr,
        "\r page %zu/%zu [%s%s] %3d%%  moves %zu/%zu (sent %zu)  drawn %.0f/%.0f mm  %s left ",
        page + 1, pages_, std::string(filled, '#').c_str(),
        std::string(width - filled, '.').c_str(), static_cast<int>(frac * 100), p.done, p.total,
        p.sent, p.drawn_mm, p.total_draw_mm, clock_text(p.remaining_s).c_str());
    std::fflush(stderr);
    return;
  }
  const int decile = static_cast<int>(frac * 10);
  if (decile <= decile_ && p.elapsed_s - last_ < 30) return;
  decile_ = decile;
  last_ = p.elapsed_s;
  std::fprintf(
      stderr,
      "page %zu/%zu: %d%% (%zu/%zu moves, %.0f of %.0f mm drawn, %s elapsed, about %s left)\n",
      page + 1, pages_, static_cast<int>(frac * 100), p.done, p.total, p.drawn_mm, p.total_draw_mm,
      clock_text(p.elapsed_s).c_str(), clock_text(p.remaining_s).c_str());
}

void WriteConsole::page_finished(const pipeline::PageEnd& end) {
  if (tty_) std::fprintf(stderr, "\n");
  const size_t i = end.page.page;
  const link::StreamResult& r = end.result;
  const link::Progress& p = r.progress;
  const double machine_s =
      machine_clock_s ? machine_clock_s() - page_start_s_ : p.elapsed_s * speed;
  std::fprintf(
      stderr,
      "page %zu/%zu: %zu of %zu moves done in %s (machine time), %.1f mm drawn, %zu underruns\n",
      i + 1, pages_, p.done, p.total, clock_text(machine_s).c_str(), p.drawn_mm, p.underruns);
  if (r.outcome == link::StreamResult::Outcome::kDone && end.checked_home) {
    const link::HomeCheck& hc = r.home_check;
    if (!hc.reported) {
      std::fprintf(stderr,
                   "home check: no report came from the machine (its DRIFT line was "
                   "lost or damaged, or it was not homed)\n");
    } else if (hc.lost_steps()) {
      std::fprintf(stderr,
                   "home check: %s; the strokes drawn after the steps were lost are shifted by "
                   "as much (a stalled or overloaded motor, or too high a speed)\n",
                   hc.text().c_str());
      code_ = 4;
    } else {
      std::fprintf(stderr, "home check: %s\n", hc.text().c_str());
    }
  }
  if (r.outcome != link::StreamResult::Outcome::kDone) {
    const size_t total = end.page.job.moves.size();
    const std::string where = p.stroke < 0 ? "before the first stroke"
                                           : "in stroke " + std::to_string(p.stroke + 1) + " of " +
                                                 std::to_string(end.page.job.strokes);
    std::fprintf(stderr, "page %zu/%zu: %s; stopped after move %zu of %zu (%s)%s\n", i + 1, pages_,
                 r.message.c_str(), end.done, total, where.c_str(),
                 r.pen_lifted ? ", pen lifted" : "");
    code_ = r.outcome == link::StreamResult::Outcome::kCancelled ? 130 : 3;
    const bool page_complete = end.done == total;
    if (page_complete) {
      std::fprintf(stderr, "page %zu/%zu: every move was done: the page is complete\n", i + 1,
                   pages_);
    }
    const bool last = end.index + 1 == jobs_.size();
    if (!(page_complete && last) && !journal_path.empty()) {
      const std::string from = page_complete
                                   ? "page " + std::to_string(jobs_[end.index + 1].page + 1)
                                   : "move " + std::to_string(end.done + 1);
      std::fprintf(stderr,
                   "job %lld is in the journal (%s): `penscript write --resume %lld` and the "
                   "same --port or --vm homes the machine and continues from %s\n",
                   static_cast<long long>(journal_id), journal_path.c_str(),
                   static_cast<long long>(journal_id), from.c_str());
    }
  }
  if (page_drawn) page_drawn(end.page);
}

}  // namespace app
