// penscript-torch adapt-job: post-training for a process without libtorch (the web server's Adapt
// button, src/synth/rnn/adapt_process.h). Reads one request from standard input and answers on
// standard output, one JSON object per line (src/synth/rnn/adapt_wire.h); SIGTERM or SIGINT
// cancels as Ctrl-C does `penscript adapt`: the run stops at the next step and keeps the best so
// far, or writes nothing.
#include <signal.h>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>

#include "command.h"
#include "synth/rnn/adapt.h"
#include "synth/rnn/adapt_wire.h"

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void on_cancel(int) {
  g_cancel.store(true);
}

void answer(const nlohmann::json& line) {
  std::cout << line.dump() << std::endl;
}

int run_adapt_job() {
  struct sigaction action {};
  action.sa_handler = on_cancel;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
  // The parent holds SIGTERM blocked until here (adapt_process.cpp): a cancel sent while this
  // process was starting is delivered now, to the handler.
  sigset_t term;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  sigprocmask(SIG_UNBLOCK, &term, nullptr);
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);  // spinning OpenMP workers slow a shared machine
  try {
    const std::string text{std::istreambuf_iterator<char>(std::cin),
                           std::istreambuf_iterator<char>()};
    synth::rnn::AdaptRequest request;
    try {
      request = synth::rnn::request_from_json(nlohmann::json::parse(text));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("adapt-job: a malformed request: ") + e.what());
    }
    const synth::rnn::AdaptResult r = synth::rnn::adapt_style(
        request.options, request.samples,
        [](const synth::rnn::AdaptProgress& p) {
          answer({{"progress", synth::rnn::progress_to_json(p)}});
        },
        &g_cancel);
    answer({{"result", synth::rnn::result_to_json(r)}});
    return 0;
  } catch (const std::exception& e) {
    answer({{"error", synth::rnn::error_to_json(e)}});
    return 1;
  }
}

app::CommandRegistration adapt_job_command{
    {"adapt-job",
     "post-train for `penscript serve`: a JSON request on stdin, JSON lines on stdout (not for "
     "people: use `penscript adapt`)",
     [](CLI::App&) -> std::function<int()> { return [] { return run_adapt_job(); }; }}};

}  // namespace
