// penscript adapt --style NAME [--samples DIR | --db FILE] [--steps N] ...: post-trains the
// handwriting network on a writer's lines and writes the style file (docs/training.md) that
// `penscript write/synth --engine rnn --style NAME` then uses. Ctrl-C stops at the next step and
// keeps the best so far (or nothing, if nothing beat the pretrained network); the file is written
// whole or not at all. In the penscript-torch helper, which `penscript adapt` execs
// (apps/penscript/cmd_torch.cpp).
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "command.h"
#include "ink/ink_json.h"
#include "synth/rnn/adapt.h"
#include "torch_commands.h"
#if __has_include("server/store.h")
#include "server/store.h"
#define PENSCRIPT_ADAPT_HAS_STORE 1
#endif

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void on_adapt_interrupt(int) {
  g_cancel.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process (the file stays whole)
}

struct AdaptArgs {
  synth::rnn::AdaptOptions options;
  std::string samples_dir, database = "penscript.db", trainable = "top";
  bool no_augment = false;
  CLI::Option *steps_option = nullptr, *lr_option = nullptr;  // given, or the method's defaults
  double x_height = 0;  // of the samples in their units, when known; 0: estimated from the ink
};

// Every *.json in `dir` (sorted by name): ink JSON files, each with its "text".
std::vector<synth::rnn::StyleSample> samples_from_dir(const std::string& dir, double x_height) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::invalid_argument("no such folder of samples: " + dir);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<synth::rnn::StyleSample> samples;
  for (const fs::path& f : files) {
    synth::rnn::StyleSample s;
    s.ink = ink::load_json(f.string());  // FormatError names the file
    s.text = s.ink.text;
    s.label = f.string();
    s.x_height = x_height;
    samples.push_back(std::move(s));
  }
  if (samples.empty())
    throw std::invalid_argument(dir + " has no ink JSON files (*.json, each with its \"text\")");
  return samples;
}

#ifdef PENSCRIPT_ADAPT_HAS_STORE
// The style's samples the web UI stored (penscript serve --db FILE).
std::vector<synth::rnn::StyleSample> samples_from_db(const std::string& path,
                                                     const std::string& style) {
  if (!std::filesystem::exists(path))
    throw std::invalid_argument("no database " + path +
                                ": give --samples DIR or the --db of `penscript serve`");
  server::Store store(path);
  std::vector<synth::rnn::StyleSample> samples;
  for (const server::SampleRecord& r : store.samples(style)) {
    synth::rnn::StyleSample s;
    s.label = path + ": sample " + std::to_string(r.id);
    try {
      s.ink = ink::from_json(r.ink_json);
    } catch (const ink::FormatError& e) {
      throw synth::rnn::SampleError(s.label + ": " + e.what());
    }
    s.text = r.text.empty() ? s.ink.text : r.text;
    samples.push_back(std::move(s));
  }
  if (samples.empty())
    throw std::invalid_argument(path + " has no samples of the style '" + style + "'");
  return samples;
}
#endif

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int run_adapt(AdaptArgs& a) {
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);  // spinning OpenMP workers slow a shared machine
  synth::rnn::AdaptOptions& o = a.options;
  synth::rnn::check_style_name(o.style);
  o.trainable = synth::rnn::parse_trainable(a.trainable);
  if (o.trainable == synth::rnn::Trainable::style) {
    if (a.steps_option->count() == 0) o.steps = synth::rnn::kStyleFitSteps;
    if (a.lr_option->count() == 0) o.learning_rate = synth::rnn::kStyleFitLearningRate;
  }
  o.augment = !a.no_augment;
  std::vector<synth::rnn::StyleSample> samples;
  if (!a.samples_dir.empty()) {
    samples = samples_from_dir(a.samples_dir, a.x_height);
  } else {
#ifdef PENSCRIPT_ADAPT_HAS_STORE
    samples = samples_from_db(a.database, o.style);
#else
    throw std::invalid_argument("give the samples with --samples DIR");
#endif
  }
  std::cout << "adapting style '" << o.style << "' on " << samples.size() << " line(s), training "
            << a.trainable << ", at most " << o.steps << " steps (Ctrl-C keeps the best so far)"
            << std::endl;
  g_cancel = false;
  std::signal(SIGINT, on_adapt_interrupt);
  auto progress = [](const synth::rnn::AdaptProgress& p) {
    if (!p.evaluated && p.step % 10 != 0) return;
    std::cout << "step " << p.step << "/" << p.total << "  train " << fixed(p.train_loss)
              << " nats/point";
    if (p.evaluated)
      std::cout << "  held-out " << fixed(p.heldout_loss) << " (best " << fixed(p.best_heldout)
                << " at step " << p.best_step << ")";
    std::cout << "  " << fixed(p.seconds, 0) << " s" << std::endl;
  };
  const synth::rnn::AdaptResult r = synth::rnn::adapt_style(o, samples, progress, &g_cancel);
  std::signal(SIGINT, SIG_DFL);
  std::cout << "train lines " << r.train_lines << ": " << fixed(r.train_before) << " -> "
            << fixed(r.train_after) << " nats/point; held-out " << r.heldout_lines << ": "
            << fixed(r.heldout_before) << " -> " << fixed(r.heldout_after) << " (best step "
            << r.best_step << " of " << r.steps << ", " << fixed(r.seconds, 0) << " s)"
            << (r.cancelled ? ", interrupted" : "") << "\n";
  if (!r.saved) {
    std::cout << "interrupted before the network improved on the held-out line: nothing written\n";
    return 130;
  }
  if (r.best_step == 0 && r.heldout_lines > 0)
    std::cout << "post-training did not beat the pretrained network on the held-out line: the "
                 "style keeps its parameters and primes with a line\n";
  std::cout << "wrote " << r.path << " (priming with \"" << r.priming_text << "\")\n"
            << "use it: penscript write --engine rnn --style " << o.style << " ...\n";
  return r.cancelled ? 130 : 0;
}

app::CommandRegistration adapt_command{
    {"adapt", app::kAdaptDescription, [](CLI::App& sub) -> std::function<int()> {
       auto a = std::make_shared<AdaptArgs>();
       auto& o = a->options;
       sub.add_option("--style", o.style, "the style's name (models/styles/NAME.psstyle)")
           ->required();
       sub.add_option("--samples", a->samples_dir, "folder of ink JSON files, each with its text");
#ifdef PENSCRIPT_ADAPT_HAS_STORE
       sub.add_option("--db", a->database,
                      "without --samples: the style's samples in the web UI's database")
           ->capture_default_str();
#endif
       sub.add_option("--model", o.model_path, "base network (default: the shipped model)");
       sub.add_option("-o,--output", o.output, "style file (default models/styles/NAME.psstyle)");
       a->steps_option = sub.add_option("--steps", o.steps,
                                        "at most this many updates (--train style: " +
                                            std::to_string(synth::rnn::kStyleFitSteps) + ")")
                             ->capture_default_str();
       a->lr_option = sub.add_option("--lr", o.learning_rate,
                                     "Adam learning rate (--train style: " +
                                         fixed(synth::rnn::kStyleFitLearningRate, 2) + ")")
                          ->capture_default_str();
       sub.add_option("--train", a->trainable,
                      "what trains: output, top (last LSTM + output), all, or style (only the "
                      "writer's style vector, the network frozen; a network with style inputs)")
           ->capture_default_str();
       sub.add_option("--heldout", o.heldout, "lines held out for early stopping")
           ->capture_default_str();
       sub.add_option("--validate-every", o.validate_every, "steps between held-out evaluations")
           ->capture_default_str();
       sub.add_option("--patience", o.patience, "evaluations without improvement before stopping")
           ->capture_default_str();
       sub.add_flag("--no-augment", a->no_augment, "no slant/scale/speed jitter");
       sub.add_option("--rehearsal", o.rehearsal,
                      "lines like the pretraining corpus's joining every batch (keeps other texts "
                      "legible); 0 = none")
           ->capture_default_str();
       sub.add_option("--l2-sp", o.l2_sp,
                      "weight of the pull towards the pretrained weights (lambda * |w - w0|^2)")
           ->capture_default_str();
       sub.add_option("--x-height", a->x_height,
                      "the samples' x-height in their units, baseline at y = 0 (corpus lines: "
                      "2.5); default: estimated from the ink");
       sub.add_option("--max-seconds", o.max_seconds, "time budget; the best so far is kept")
           ->capture_default_str();
       sub.add_option("--seed", o.seed, "held-out choice, jitter")->capture_default_str();
       sub.add_option("--threads", o.threads, "libtorch threads")->capture_default_str();
       return [a] { return run_adapt(*a); };
     }}};

}  // namespace
