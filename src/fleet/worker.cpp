#include "fleet/worker.h"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "fleet/document_pages.h"
#include "pipeline/page_job.h"
#include "pipeline/resume_jobs.h"
#include "pipeline/run.h"

namespace fleet {
namespace {

using Clock = std::chrono::steady_clock;

// Reports a job's progress to the queue at most every heartbeat, and turns a cancel, a stop asked
// for and a queue that cannot be reached or refuses a report into a stop between moves (the pen
// lifted). The reports go from a thread of their own: a queue server that is slow to answer (a
// PostgreSQL host gone from the network takes its connect timeout) must not hold up the moves
// while the pen is down. Only the newest progress waits to be sent. flush() sends it and ends
// the thread; the flags are read after it.
class QueueReporter : public pipeline::RunObserver {
 public:
  QueueReporter(Queue& queue, const Job& job, const WorkerOptions& options, std::string resume,
                size_t done_before, size_t total)
      : queue_(queue),
        job_(job),
        options_(options),
        resume_(std::move(resume)),
        base_(done_before),
        total_(total),
        thread_([this] { send_reports(); }) {}
  ~QueueReporter() override { flush(); }

  std::atomic<bool> halt{false};
  bool cancelled = false;
  std::string queue_lost;     // why, when the queue could not be reached
  std::string queue_refused;  // why, when it refused a report (the job was taken from us)

  std::string before_page(const pipeline::PageJob& page) override {
    if (!options_.stop_for_sheets) return {};
    return "page " + std::to_string(page.page + 1) +
           " needs a fresh sheet: put it in, then `penscript queue confirm " +
           std::to_string(job_.id) + "`";
  }
  void progress(const pipeline::PageProgress& p) override {
    if (options_.stop && options_.stop->load()) halt = true;
    report(base_ + p.done - p.page.first, false);
  }
  void page_finished(const pipeline::PageEnd& end) override {
    base_ += end.done - end.page.first;
    report(base_, true);
  }

  // Sends the last progress asked for, then stops the reporting thread; the queue is the caller's
  // again.
  void flush() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void report(size_t done, bool now) {
    const Clock::time_point t = Clock::now();
    if (!now && t - last_ < std::chrono::duration<double>(options_.heartbeat_s)) return;
    last_ = t;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = done;
    }
    wake_.notify_one();
  }

  void send_reports() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return pending_ || quit_; });
      if (!pending_) return;  // quit, nothing left to send
      const size_t done = *pending_;
      pending_.reset();
      lock.unlock();
      send(done);
      lock.lock();
    }
  }

  void send(size_t done) {
    if (!queue_refused.empty() || cancelled) return;  // stopping already; the job is not ours
    try {
      if (!queue_.progress(job_.id, options_.machine, static_cast<int64_t>(done),
                           static_cast<int64_t>(total_), resume_)) {
        cancelled = true;
        halt = true;
      }
      if (queue_.heartbeat(options_.machine) == MachineState::paused) halt = true;
    } catch (const QueueUnreachable& e) {
      queue_lost = e.what();
      halt = true;
    } catch (const QueueError& e) {
      queue_refused = e.what();
      halt = true;
    }
  }

  Queue& queue_;
  const Job& job_;
  const WorkerOptions& options_;
  const std::string resume_;
  size_t base_;
  const size_t total_;
  Clock::time_point last_{};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<size_t> pending_;  // the newest progress not sent yet
  bool quit_ = false;
  std::thread thread_;  // last: starts once the members it uses exist
};

size_t moves_left(const std::vector<pipeline::PageJob>& pages) {
  size_t n = 0;
  for (const pipeline::PageJob& p : pages) n += p.job.moves.size() - p.first;
  return n;
}

bool stopped(const WorkerOptions& o) {
  return o.stop && o.stop->load();
}

void idle(const WorkerOptions& o) {
  const Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(o.poll_s));
  while (!stopped(o) && Clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// Runs steps against the queue and, while it cannot be reached, waits: the worker takes no new
// job and reports nothing until it answers, saying once that it is gone and once that it is back.
struct QueueWait {
  const WorkerOptions& options;
  const WorkerLog& log;
  bool gone = false;

  // Runs `step` until it gets through; false when told to stop first.
  bool until_answered(const std::function<void()>& step) {
    for (;;) {
      try {
        step();
        if (gone) log("the queue answers again");
        gone = false;
        return true;
      } catch (const QueueUnreachable& e) {
        if (!gone) log(std::string("the queue cannot be reached; waiting for it: ") + e.what());
        gone = true;
      }
      if (stopped(options)) return false;
      idle(options);
      if (stopped(options)) return false;
    }
  }
};

struct Planned {
  std::vector<pipeline::PageJob> pages;
  int64_t journal_job = 0;
  size_t done_before = 0;
};

// A confirmed job continues from its journal; any other is written from its document.
Planned plan(const Job& job, const machine::Profile& profile, journal::Journal& journal) {
  Planned out;
  if (const int64_t id = journal_job_of(job.resume_point)) {
    const journal::JobEntry entry = pipeline::job_to_resume(journal, std::to_string(id), profile);
    pipeline::ResumedPages r = pipeline::resume_pages(journal, entry);
    journal.set_state(entry.id, journal::kRunning);
    out.pages = std::move(r.pages);
    out.journal_job = entry.id;
    out.done_before = r.done_already;
    return out;
  }
  DocumentPages doc = document_pages(job.document, job.seed, profile);
  out.pages = pipeline::plan_jobs(std::move(doc.pages), profile);
  const std::string source = pipeline::journal_source("penscript worker", doc.source, doc.size,
                                                      out.pages, out.pages.size());
  out.journal_job = pipeline::begin_journal(journal, source, profile, out.pages);
  return out;
}

}  // namespace

std::string resume_point_json(const std::string& journal_path, int64_t journal_job) {
  return nlohmann::json{{"journal", journal_path}, {"job", journal_job}}.dump();
}

int64_t journal_job_of(const std::string& resume_point) {
  if (resume_point.empty()) return 0;
  const nlohmann::json j = nlohmann::json::parse(resume_point, nullptr, false);
  if (!j.is_object() || !j.contains("job") || !j["job"].is_number_integer()) return 0;
  return j["job"].get<int64_t>();
}

WorkerSummary run_worker(Queue& queue, link::Streamer& streamer, const machine::Profile& profile,
                         journal::Journal& journal, const WorkerOptions& options,
                         const WorkerLog& log) {
  WorkerSummary summary;
  QueueWait wait{options, log};
  const std::string& me = options.machine;
  while (!stopped(options)) {
    std::optional<Job> job;
    const bool answered = wait.until_answered([&] {
      if (options.offline_after_s > 0) {
        const Reaped r = queue.reap(static_cast<int64_t>(options.offline_after_s * 1000));
        for (const std::string& m : r.machines) log("machine " + m + " is offline");
      }
      job = queue.claim(me);
    });
    if (!answered) break;
    if (!job) {
      if (options.until_empty) break;
      idle(options);
      continue;
    }
    const std::string name = "job " + std::to_string(job->id) + " (" + job->title + ")";
    // A step whose commit was lost in doubt may have been made: then it is done already.
    const auto settle = [&](JobState after, const std::function<void()>& step) {
      bool lost = false;
      return wait.until_answered([&] {
        try {
          step();
        } catch (const QueueUnreachable&) {
          lost = true;
          throw;
        } catch (const QueueError&) {
          const Job j = queue.job(job->id);
          if (!lost || j.state != after || j.machine != me) throw;
        }
      });
    };
    Planned planned;
    try {
      planned = plan(*job, profile, journal);
    } catch (const std::exception& e) {  // a document it cannot write: nothing moved
      const std::string why = e.what();
      settle(JobState::writing, [&] { queue.start(job->id, me); });
      settle(JobState::failed, [&] { queue.fail(job->id, me, why); });
      log(name + ": failed: " + why);
      ++summary.failed;
      continue;
    }
    const size_t total = planned.done_before + moves_left(planned.pages);
    const std::string resume = resume_point_json(journal.path(), planned.journal_job);
    if (!settle(JobState::writing, [&] { queue.start(job->id, me); }) || !wait.until_answered([&] {
          queue.progress(job->id, me, static_cast<int64_t>(planned.done_before),
                         static_cast<int64_t>(total), resume);
        })) {
      break;
    }
    log(name + ": writing " + std::to_string(planned.pages.size()) + " page(s), " +
        std::to_string(total) + " moves (journal job " + std::to_string(planned.journal_job) + ")" +
        (planned.done_before ? ", continuing from move " + std::to_string(planned.done_before + 1)
                             : ""));
    const double clock_before = options.machine_clock_s ? options.machine_clock_s() : 0;

    for (;;) {  // once, and again each time the queue was lost and came back
      QueueReporter reporter(queue, *job, options, resume, planned.done_before, total);
      pipeline::RunOptions run;
      run.home_check = options.home_check;
      run.speed = options.speed;
      run.journal = &journal;
      run.journal_id = planned.journal_job;
      run.stop = &reporter.halt;
      pipeline::RunResult result;
      try {
        result = pipeline::run_jobs(streamer, profile, planned.pages, run, reporter);
      } catch (const std::exception& e) {  // the machine was lost: its position is unknown
        reporter.flush();
        const std::string why = e.what();
        settle(JobState::needs_attention, [&] { queue.needs_attention(job->id, me, resume, why); });
        log(name + ": needs attention: " + why);
        throw;
      }
      reporter.flush();
      if (!reporter.queue_refused.empty()) {
        throw QueueError("the queue refused a report on " + name +
                         " (stopped with the pen lifted; its journal job " +
                         std::to_string(planned.journal_job) +
                         " can be resumed): " + reporter.queue_refused);
      }
      if (!reporter.queue_lost.empty() && result.state != journal::kDone) {
        // The machine is fine and the job is still ours: wait, pen lifted, then go on from the
        // journal, unless a person has decided otherwise meanwhile.
        log(name + ": stopped with the pen lifted until the queue answers: " + reporter.queue_lost);
        Job now;
        if (!wait.until_answered([&] { now = queue.job(job->id); })) {
          log(name + ": left writing; its journal job " + std::to_string(planned.journal_job) +
              " can be resumed");
          return summary;
        }
        if (now.state == JobState::writing && now.machine == me) {
          Job again = *job;
          again.resume_point = resume;
          planned = plan(again, profile, journal);
          log(name + ": continuing from move " + std::to_string(planned.done_before + 1));
          continue;
        }
        log(name + ": not continued: it is " + to_string(now.state) + " now");
        if (now.state == JobState::needs_attention) ++summary.need_attention;
        break;
      }
      if (result.state == journal::kDone) {
        if (!settle(JobState::done, [&] { queue.finish(job->id, me); })) {
          log(name + ": written, but the queue was not told before the worker stopped");
          return summary;
        }
        std::string line = name + ": done";
        if (options.machine_clock_s) {
          char buf[64];
          std::snprintf(buf, sizeof buf, " in %.3f s of machine time",
                        options.machine_clock_s() - clock_before);
          line += buf;
        }
        log(line + (result.lost_steps ? " (the home check found steps lost)" : ""));
        ++summary.done;
      } else if (reporter.cancelled) {
        log(name + ": cancelled; stopped with the pen lifted");
      } else {
        const std::string why = result.message.empty() ? result.state : result.message;
        settle(JobState::needs_attention, [&] { queue.needs_attention(job->id, me, resume, why); });
        log(name + ": needs attention: " + why);
        ++summary.need_attention;
      }
      break;
    }
  }
  return summary;
}

}  // namespace fleet
