// The personal-style benchmark (issues #7 and #20): on writers the network never trained on (a
// corpus's valid writers to tune settings on, its test writers to report on), from 5, 10 and 20 of
// a writer's lines, how close generated lines come to that writer's other lines (the reference:
// the writer's last --eval lines), in units of how much writers differ (style_features.h), and
// Tesseract CER (`--psm 13`, bench/legibility's rendering) of the same lines next to the CER of
// the writer's own reference lines. The conditions:
//   pretrained            the network as it is, the average writer;
//   primed                the network primed with one of the samples (as `--style FILE.json`);
//   style vector          only the writer's style vector fitted (`adapt --train style`; a
//                         network with style inputs), not primed;
//   style vector + primed the style file as `penscript adapt` writes it: the vector and priming;
//   post-trained (top)    adapt_style's post-training (--train, default top), primed;
// and with --baseline FILE (e.g. the network before style inputs) its pretrained, primed and
// post-trained lines in the same run. Adaptation runs on --threads (1: the one core).
//   style_bench --corpus DIR [--split valid|test] [--model FILE] [--baseline FILE] [--writers N]
//               [--only ID,ID]
//               [--sizes 5,10,20] [--eval N] [--threads N] [--out DIR]
//               [--figure FILE.svg] [--no-ocr] [--no-post-train] [--train output|top|all]
//               [--steps N] [--lr X] [--l2-sp X] [--rehearsal N] [--patience N]
//               [--max-seconds S] (the wall-clock budget of each adaptation, default 540)
//               [--style-steps N] [--style-lr X] [--style-patience N]
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <iostream>

#include "bench_args.h"
#include "bench_writer.h"
#include "results.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/network_shape.h"
#include "synth/rnn/rnn_engine.h"
#include "writer_kind.h"
#include "writers.h"

namespace {

using namespace style_bench;

void describe(const std::string& what, const std::string& path,
              const synth::rnn::ModelFile& model) {
  const auto training = model.header.value("training", nlohmann::json::object());
  std::cout << what << " " << path << ": step " << training.value("steps", 0) << ", valid "
            << training.value("valid_nats_per_point", 0.0) << " nats/point, style inputs "
            << model.header.value("style", 0) << "\n";
}

// The yardstick: the spread (and median) of the training writers' mean features, the broadest
// population of hands the corpus has; the same units for the valid and the test writers.
std::pair<Union, Union> population(const std::string& corpus, const synth::rnn::ModelFile& model,
                                   double rate_hz) {
  const auto train = read_writers(corpus + "/train.jsonl", {}, model, 20);
  std::vector<Union> means;
  for (const auto& [id, w] : train)
    if (w.lines.size() >= 5) means.push_back(mean_union(inks(w.lines, rate_hz), kXh));
  if (means.size() < 3) throw std::runtime_error("fewer than 3 training writers with 5 lines");
  std::cout << "writer spread over " << means.size() << " training writers:";
  const Union spread = union_spread(means);
  for (size_t k = 0; k < kUnionFeatures; ++k)
    std::cout << " " << humanlike::kFeatureNames[k] << " " << spread[k];
  const Union median = union_median(means);
  std::cout << "\nwriter median:";
  for (size_t k = 0; k < kUnionFeatures; ++k)
    std::cout << " " << humanlike::kFeatureNames[k] << " " << median[k];
  std::cout << "\n";
  return {spread, median};
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_THREAD_LIMIT", "1", 0);  // tesseract's threads only contend on a busy machine
  try {
    BenchArgs a = parse_args(argc, argv);
    if (a.model.empty()) a.model = synth::rnn::default_model_path();
    ::mkdir(a.out.c_str(), 0755);
    const synth::rnn::ModelFile model = synth::rnn::load_model_file(a.model);
    describe("model", a.model, model);
    if (!a.baseline.empty())
      describe("baseline", a.baseline, synth::rnn::load_model_file(a.baseline));
    const synth::corpus::Meta meta = synth::corpus::read_meta(a.corpus + "/meta.json");
    const double rate = meta.rate_hz > 0 ? meta.rate_hz : 40;
    const std::vector<int>& ids = a.split == "valid" ? meta.valid_writers : meta.test_writers;
    std::cout << "split " << a.split << " (" << (a.split == "valid" ? "tuning" : "evaluation")
              << "): " << ids.size() << " writers\n";
    const auto [spread, median] = population(a.corpus, model, rate);

    // The candidates: writers with the smallest size and the reference lines; their kinds.
    const size_t smallest = *std::min_element(a.sizes.begin(), a.sizes.end());
    std::map<int, Writer> writers =
        read_writers(a.corpus + "/" + a.split + ".jsonl", std::set<int>(ids.begin(), ids.end()),
                     model, SIZE_MAX);
    std::vector<Candidate> candidates;
    std::cout
        << "\n| writer | usable lines | kind (reference lines) | slant | lifts | extent | width "
           "|\n|---|---:|---|---:|---:|---:|---:|\n";
    for (const auto& [id, w] : writers) {
      if (w.lines.size() < smallest + a.eval) continue;
      const std::vector<synth::corpus::Record> ref(w.lines.end() - std::ptrdiff_t(a.eval),
                                                   w.lines.end());
      const Union f = mean_union(inks(ref, rate), kXh);
      candidates.push_back({id, writer_kind(f, median, spread), w.lines.size()});
      std::cout << "| " << id << " | " << w.lines.size() << " | " << candidates.back().kind.name()
                << " | " << f[0] << " | " << f[3] << " | " << f[2] << " | " << f[1] << " |\n";
    }
    if (candidates.empty())
      throw std::runtime_error("no " + a.split + " writer has " +
                               std::to_string(smallest + a.eval) +
                               " usable lines: smaller --sizes or --eval");

    BenchContext ctx{
        a,
        model,
        rate,
        Results(spread, a.ocr, a.out, std::cout),
        synth::rnn::make_rnn_engine(a.model, a.threads),
        a.baseline.empty() ? nullptr : synth::rnn::make_rnn_engine(a.baseline, a.threads)};
    std::cout << "\nchosen:";
    std::vector<size_t> chosen;
    if (a.only.empty()) chosen = choose_writers(candidates, a.writers);
    for (size_t id : a.only)
      for (size_t i = 0; i < candidates.size(); ++i)
        if (candidates[i].id == int(id)) chosen.push_back(i);
    for (size_t i : chosen)
      std::cout << " " << candidates[i].id << " (" << candidates[i].kind.name() << ")";
    std::cout << "\nbias " << synth::Options{}.bias << ", seed 11; adaptation on " << a.threads
              << " thread(s)\n\n";
    ctx.results.print_header();
    Figure figure;
    for (size_t i : chosen) bench_writer(ctx, writers.at(candidates[i].id), figure);
    std::cout << "\nmeans over the writers measured at each size (two different writers are "
                 "about 1.4 apart)\n";
    ctx.results.print_summary();
    if (!a.figure.empty() && !figure.rows.empty()) {
      save_figure(figure, a.figure);
      std::cout << "\nfigure " << a.figure << ": " << figure.caption << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "style_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
