#include "rnn_speed.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iomanip>
#include <ostream>

namespace rnn_bench {
namespace {

using synth::rnn::SampledLine;
using synth::rnn::SampleOptions;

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

size_t characters(const std::vector<std::string>& texts) {
  size_t n = 0;
  for (const auto& t : texts) n += t.size();
  return n;
}

}  // namespace

SpeedReport measure_speed(const synth::rnn::Sampler& sampler, const std::vector<std::string>& page,
                          const std::string& line, const synth::rnn::Priming* priming, int threads,
                          int runs) {
  SpeedReport r;
  r.threads = threads;
  SampleOptions o;
  for (int run = 0; run < runs; ++run) {
    o.seed = uint64_t(run + 1);
    o.threads = 1;
    time_into(r.line, [&] { return sampler.sample({line}, o, priming); });
    o.threads = threads;
    time_into(r.page, [&] { return sampler.sample(page, o, priming); });
  }
  r.line.chars = line.size();
  r.page.chars = characters(page);
  return r;
}

void print_speed(std::ostream& out, const SpeedReport& r) {
  auto row = [&](const std::string& what, const Timing& t) {
    const double c = double(t.chars);
    out << "| " << what << " | " << t.wall_s * 1000 << " ms | " << t.wall_s * 1000 / c << " | "
        << t.cpu_s * 1000 / c << " |\n";
  };
  out << std::fixed << std::setprecision(2)
      << "\n| sampling | wall | ms/char wall | ms/char CPU |\n|---|---:|---:|---:|\n";
  row("one " + std::to_string(r.line.chars) + "-character line, 1 thread", r.line);
  row("30 lines (" + std::to_string(r.page.chars) + " characters), " + std::to_string(r.threads) +
          " threads",
      r.page);
  out << std::setprecision(4)
      << "speed cpu_ms_per_char line=" << r.line.cpu_s * 1000 / double(r.line.chars)
      << " page=" << r.page.cpu_s * 1000 / double(r.page.chars) << "\n";
}

}  // namespace rnn_bench
