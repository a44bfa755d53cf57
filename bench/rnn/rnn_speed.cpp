#include "rnn_speed.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <ostream>
#include <thread>

namespace rnn_bench {
namespace {

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

template <typename F>
void time_into(Timing& best, F&& run) {
  const auto wall = std::chrono::steady_clock::now();
  const double cpu = process_cpu_s();
  const std::vector<SampledLine> lines = run();
  best.cpu_s = std::min(best.cpu_s, process_cpu_s() - cpu);
  best.wall_s = std::min(
      best.wall_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count());
  best.points = 0;
  for (const SampledLine& l : lines) best.points += l.offsets.size();
}

// The previous engine's way over threads: lines dealt round-robin into one batch per thread.
std::vector<SampledLine> previous_page(const BaselineSampler& sampler,
                                       const std::vector<std::string>& page,
                                       const SampleOptions& options, const Priming* priming,
                                       int threads) {
  std::vector<SampledLine> out(page.size());
  std::vector<std::thread> workers;
  for (size_t g = 0; g < size_t(threads); ++g)
    workers.emplace_back([&, g] {
      std::vector<std::string> texts;
      std::vector<size_t> ids;
      for (size_t j = g; j < page.size(); j += size_t(threads)) {
        texts.push_back(page[j]);
        ids.push_back(j);
      }
      if (texts.empty()) return;
      auto lines = sampler.sample(texts, options, priming, ids);
      for (size_t j = 0; j < ids.size(); ++j) out[ids[j]] = std::move(lines[j]);
    });
  for (auto& w : workers) w.join();
  return out;
}

size_t characters(const std::vector<std::string>& texts) {
  size_t n = 0;
  for (const auto& t : texts) n += t.size();
  return n;
}

}  // namespace

SpeedReport measure_speed(const synth::rnn::Sampler& current, const BaselineSampler& previous,
                          const std::vector<std::string>& page, const std::string& line,
                          const Priming* priming, int threads, int runs) {
  SpeedReport r;
  r.threads = threads;
  SampleOptions o;
  for (int run = 0; run < runs; ++run) {
    o.seed = uint64_t(run + 1);
    o.threads = 1;
    time_into(r.line, [&] { return current.sample({line}, o, priming); });
    time_into(r.line_baseline, [&] { return previous.sample({line}, o, priming); });
    o.threads = threads;
    time_into(r.page, [&] { return current.sample(page, o, priming); });
    time_into(r.page_baseline, [&] { return previous_page(previous, page, o, priming, threads); });
  }
  r.line.chars = r.line_baseline.chars = line.size();
  r.page.chars = r.page_baseline.chars = characters(page);

  // The two samplers compute the same network: teacher-force one sampled line through both.
  o.threads = 1;
  const SampledLine sampled = current.sample({line}, o, priming).at(0);
  synth::rnn::Example ex;
  const auto& info = current.info();
  for (char c : line) ex.chars.push_back(int(info.alphabet.find(c)));
  for (const auto& p : sampled.offsets)
    ex.offsets.push_back({(p[0] - info.norm.mean[0]) / info.norm.std[0],
                          (p[1] - info.norm.mean[1]) / info.norm.std[1], p[2]});
  const auto a = current.outputs(ex), b = previous.outputs(ex);
  for (size_t t = 0; t < a.size(); ++t)
    for (size_t j = 0; j < a[t].size(); ++j)
      r.max_output_difference =
          std::max(r.max_output_difference, double(std::fabs(a[t][j] - b[t][j])));
  return r;
}

void print_speed(std::ostream& out, const SpeedReport& r) {
  auto row = [&](const std::string& what, const Timing& now, const Timing& before) {
    const double c = double(now.chars);
    out << "| " << what << " | " << now.wall_s * 1000 << " ms | " << now.wall_s * 1000 / c << " | "
        << now.cpu_s * 1000 / c << " | " << before.wall_s * 1000 / c << " | "
        << before.cpu_s * 1000 / c << " | " << before.wall_s / now.wall_s << "× | "
        << before.cpu_s / now.cpu_s << "× |\n";
  };
  out << std::fixed << std::setprecision(2)
      << "\n| sampling | wall | ms/char wall | ms/char CPU | previous sampler: ms/char wall "
         "| ms/char CPU | speed-up wall | CPU |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  row("one " + std::to_string(r.line.chars) + "-character line, 1 thread", r.line, r.line_baseline);
  row("30 lines (" + std::to_string(r.page.chars) + " characters), " + std::to_string(r.threads) +
          " threads",
      r.page, r.page_baseline);
  out << std::setprecision(6) << "\nlargest difference between the two samplers' raw outputs on "
      << "a teacher-forced line: " << r.max_output_difference << "\n";
}

}  // namespace rnn_bench
