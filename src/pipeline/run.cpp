#include "pipeline/run.h"

#include <optional>

#include "journal/progress_writer.h"
#include "link/machine_settings.h"
#include "machine/job_time.h"
#include "machine/transform.h"

namespace pipeline {

link::StreamOptions stream_options(const machine::Profile& profile) {
  link::StreamOptions so;
  so.pen_up_z = machine::Transform(profile).z_steps(profile.pen.up_z_mm);
  return so;
}

link::MachineInfo connect_machine(link::Streamer& streamer, const machine::Profile& profile) {
  streamer.connect();
  link::configure_machine(streamer, profile);
  return streamer.info();
}

int64_t begin_journal(journal::Journal& jn, const std::string& source_json,
                      const machine::Profile& profile, std::vector<PageJob>& jobs) {
  std::vector<machine::Job> pages;
  for (PageJob& pj : jobs) {
    pj.journal_page = pages.size();
    pages.push_back(pj.job);
  }
  return jn.begin(source_json, machine::profile_to_json(profile), pages);
}

const char* journal_state(link::StreamResult::Outcome outcome) {
  using O = link::StreamResult::Outcome;
  if (outcome == O::kDone) return journal::kDone;
  if (outcome == O::kCancelled || outcome == O::kRefused) return journal::kStopped;
  return journal::kInterrupted;
}

namespace {

// Where the page's journaled progress stood when the run began (a resumed page's counts).
journal::PageProgress journaled_start(journal::Journal& jn, int64_t id, size_t page) {
  const auto e = jn.job(id);
  return e && page < e->pages.size() ? e->pages[page] : journal::PageProgress{};
}

RunResult run_pages(link::Streamer& streamer, const machine::Profile& profile,
                    const std::vector<PageJob>& pages, const RunOptions& o, RunObserver& observer) {
  RunResult result;
  static const PageJob kHomeOnly;  // no moves: the streamer only homes
  const size_t runs = pages.empty() && o.home_first ? 1 : pages.size();
  link::StreamOptions& so = streamer.options();
  for (size_t k = 0; k < runs; ++k) {
    const PageJob& page = pages.empty() ? kHomeOnly : pages[k];
    if (k > 0) {
      const std::string refusal = observer.before_page(page);
      if (!refusal.empty()) {
        result.state = journal::kStopped;
        result.message = refusal;
        result.no_next_page = true;
        break;
      }
    }
    const machine::ResumePlan plan = machine::plan_resume(page.job, page.first, so.pen_up_z);
    std::optional<journal::ProgressWriter> journaled;
    if (o.journal) {
      journaled.emplace(*o.journal, o.journal_id, page.journal_page, page.job,
                        journaled_start(*o.journal, o.journal_id, page.journal_page));
    }
    so.home = o.home_first && k == 0;
    so.home_check = o.home_check && k + 1 == runs;
    so.move_time_s = machine::move_times_s(plan.job, profile);
    for (double& t_s : so.move_time_s) t_s /= o.speed;  // in the link's (wall-clock) time
    // Each move's life goes to the journal, in the page's original numbering.
    so.on_move = [&](long move, link::MoveEvent event) {
      if (!journaled || move < 0) return;
      const size_t n = plan.original_done(static_cast<size_t>(move) + 1);
      if (event == link::MoveEvent::kSent) {
        journaled->sent(n);
      } else if (event == link::MoveEvent::kAccepted) {
        journaled->accepted(n);
      } else {
        journaled->done(n);
      }
    };
    observer.page_started(k, page, plan);
    link::StreamResult r;
    try {
      r = streamer.run(
          plan.job,
          [&](const link::Progress& p) {
            observer.progress(PageProgress{k, page, plan, p, plan.original_done(p.done)});
          },
          o.stop);
    } catch (...) {
      so.on_move = nullptr;
      throw;
    }
    so.on_move = nullptr;  // it refers to this page's plan and journal writer
    if (journaled) journaled->flush();
    const size_t done = plan.original_done(r.progress.done);
    ++result.pages_run;
    result.moves_done += done - page.first;
    result.outcome = r.outcome;
    result.pen_lifted = r.pen_lifted;
    const bool checked = so.home_check;
    if (r.outcome == link::StreamResult::Outcome::kDone && checked && r.home_check.reported) {
      result.lost_steps = r.home_check.lost_steps();
    }
    observer.page_finished(PageEnd{k, page, plan, r, done, checked});
    if (r.outcome != link::StreamResult::Outcome::kDone) {
      result.state = journal_state(r.outcome);
      result.message = r.message;
      // Every move ran (the fault came during the closing home check, or before the last DONE was
      // confirmed): the page is on paper, and a resume would have nothing of it to redo.
      if (done == page.job.moves.size() && k + 1 == runs) {
        result.state = journal::kDone;
        result.message = "every move done, then: " + r.message;
      }
      break;
    }
  }
  return result;
}

}  // namespace

RunResult run_jobs(link::Streamer& streamer, const machine::Profile& profile,
                   const std::vector<PageJob>& pages, const RunOptions& options,
                   RunObserver& observer) {
  try {
    RunResult r = run_pages(streamer, profile, pages, options, observer);
    if (options.journal) options.journal->set_state(options.journal_id, r.state, r.message);
    return r;
  } catch (const std::exception& e) {
    if (options.journal) {
      try {
        options.journal->set_state(options.journal_id, journal::kFailed, e.what());
      } catch (const std::exception&) {
        // The error that stopped the run is the one to report; the journal shows it running, and
        // settle_orphans() makes it interrupted when this process has gone.
      }
    }
    throw;
  }
}

}  // namespace pipeline
