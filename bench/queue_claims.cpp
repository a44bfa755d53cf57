// The job queue's claim rate (issue 24): N simulated workers, each a thread with its own
// connection, take jobs from one queue as fast as they can (claim, start, finish: the three
// writes a real worker makes per job, without the writing). On SQLite (a file in the build tree)
// and on PostgreSQL (a throwaway server started as the tests' fixture starts it, pg_server.sh).
//   queue_claims_bench [--workers 50] [--jobs 2000] [--backend sqlite|postgres|both]
// One JSON object per backend on stdout.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fleet/queue.h"

namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json run(const std::string& backend, const std::string& url, int workers, int jobs) {
  {
    auto q = fleet::open_queue(url);
    std::vector<fleet::NewJob> batch(static_cast<size_t>(jobs));
    for (int i = 0; i < jobs; ++i) batch[static_cast<size_t>(i)] = {"j", R"({"text":"x"})", i};
    q->add_batch(batch);
  }
  std::vector<std::vector<int64_t>> taken(static_cast<size_t>(workers));
  std::vector<double> claim_s(static_cast<size_t>(workers), 0);
  std::atomic<int> errors{0};
  std::vector<std::unique_ptr<fleet::Queue>> queues;
  for (int w = 0; w < workers; ++w) queues.push_back(fleet::open_queue(url));  // not timed
  const auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w)
    threads.emplace_back([&, w] {
      const std::string me = "worker" + std::to_string(w);
      auto& q = *queues[static_cast<size_t>(w)];
      try {
        for (;;) {
          const auto c0 = Clock::now();
          auto j = q.claim(me);
          claim_s[static_cast<size_t>(w)] +=
              std::chrono::duration<double>(Clock::now() - c0).count();
          if (!j) break;
          taken[static_cast<size_t>(w)].push_back(j->id);
          q.start(j->id, me);
          q.finish(j->id, me);
        }
      } catch (const std::exception& e) {
        std::cerr << me << ": " << e.what() << "\n";
        ++errors;
      }
    });
  for (auto& t : threads) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::set<int64_t> unique;
  size_t total = 0;
  for (const auto& t : taken) {
    unique.insert(t.begin(), t.end());
    total += t.size();
  }
  double claim_total = 0;
  for (double s : claim_s) claim_total += s;
  return {{"backend", backend},
          {"workers", workers},
          {"jobs", jobs},
          {"claimed", total},
          {"claimed_twice", total - unique.size()},
          {"errors", errors.load()},
          {"wall_s", wall},
          {"jobs_per_s", static_cast<double>(total) / wall},
          {"mean_claim_ms", 1000 * claim_total / static_cast<double>(total + workers)}};
}

}  // namespace

int main(int argc, char** argv) {
  int workers = 50, jobs = 2000;
  std::string backend = "both";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--workers")
      workers = std::stoi(v);
    else if (k == "--jobs")
      jobs = std::stoi(v);
    else if (k == "--backend")
      backend = v;
    else {
      std::cerr << "queue_claims_bench: unknown option " << k << "\n";
      return 2;
    }
  }
  const std::string tmp = std::string(QUEUE_BENCH_TMP) + "/" + std::to_string(::getpid());
  std::filesystem::create_directories(tmp);
  int rc = 0;
  try {
    if (backend == "sqlite" || backend == "both")
      std::cout << run("sqlite", "sqlite:" + tmp + "/queue.db", workers, jobs).dump() << "\n";
    if (backend == "postgres" || backend == "both") {
      const std::string dir = tmp + "/pg";
      const std::string pg = std::string("bash ") + QUEUE_BENCH_PG_SCRIPT + " ";
      if (std::system((pg + "start " + dir).c_str()) != 0) throw std::runtime_error("no server");
      try {
        std::cout
            << run("postgres", "postgresql://postgres@/postgres?host=" + dir, workers, jobs).dump()
            << "\n";
      } catch (...) {
        std::system((pg + "destroy " + dir).c_str());
        throw;
      }
      std::system((pg + "destroy " + dir).c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << "queue_claims_bench: " << e.what() << "\n";
    rc = 1;
  }
  std::filesystem::remove_all(tmp);
  return rc;
}
