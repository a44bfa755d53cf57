// The personal-style benchmark (issue #7): on writers the network never saw (the corpus's
// held-out writers), from 5, 10 and 20 of a writer's lines, how close generated lines come to that
// writer's other lines (style_measure.h), before adaptation, with priming, and after
// post-training (adapt_style, primed with its line as `--style` does); and Tesseract CER
// (`--psm 13`, the fixed rendering of bench/legibility) of the same generated lines.
//   style_bench [--model FILE] [--corpus DIR] [--writers N] [--sizes 5,10,20] [--eval N]
//               [--steps N] [--threads N] [--out DIR] [--figure FILE.svg] [--no-ocr]
//               [--train output|top|all] [--lr X] [--l2-sp X] [--rehearsal N] [--pool N]
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "ink/ink_json.h"
#include "ink/ink_svg.h"
#include "ocr.h"
#include "sentences.h"
#include "style_measure.h"
#include "synth/corpus/corpus.h"
#include "synth/rnn/adapt.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/style_file.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kXh = 2.5;  // the corpus's x-height, and the one the lines are generated at

// Edits and reference characters of Tesseract's reading of `lines`, through the one legibility
// pipeline every CER figure uses (bench/legibility/ocr.h).
std::pair<size_t, size_t> cer_counts(const std::vector<ink::Ink>& lines, const std::string& dir,
                                     const std::string& tag) {
  legibility::CerTally tally;
  for (size_t i = 0; i < lines.size(); ++i)
    tally.add(lines[i].text, legibility::ocr(lines[i], kXh, dir, tag + "-" + std::to_string(i)));
  return {tally.edits, tally.chars};
}

std::vector<size_t> parse_list(const std::string& s) {
  std::vector<size_t> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(std::stoul(item));
  return out;
}

struct Writer {
  int id = -1;
  std::string font;
  std::vector<synth::corpus::Record> lines;
};

// The held-out writers' lines from valid.jsonl: usable by the network (its alphabet, at most 40
// characters, as the network was trained), up to `per_writer` each.
std::map<int, Writer> read_writers(const std::string& corpus, const std::set<int>& ids,
                                   const synth::rnn::ModelFile& model, size_t per_writer) {
  const synth::rnn::ModelInfo info = synth::rnn::info_from_json(model.header, "model");
  synth::rnn::PrepareOptions prep;
  // The corpus's points are as the network was trained on them: in time (keep them all), or to
  // be resampled in space.
  const synth::rnn::Resampling resampling = synth::rnn::model_resampling(model);
  prep.spacing = resampling.points_per_second > 0 ? 0 : resampling.spacing;
  prep.x_height_mm = kXh;
  prep.max_chars = 40;
  prep.max_points = 700;
  std::map<int, Writer> writers;
  synth::corpus::CorpusReader reader(corpus + "/valid.jsonl");
  synth::corpus::Record r;
  size_t full = 0;
  while (full < ids.size() && reader.next(r)) {
    if (!ids.count(r.writer)) continue;
    Writer& w = writers[r.writer];
    if (w.lines.size() >= per_writer) continue;
    if (!synth::rnn::unknown_characters(info.alphabet, r.text).empty()) continue;
    if (!synth::rnn::usable(synth::rnn::prepare_line(r.text, r.points, prep), prep)) continue;
    w.id = r.writer;
    w.font = r.font;
    w.lines.push_back(r);
    if (w.lines.size() == per_writer) ++full;
  }
  return writers;
}

std::vector<ink::Ink> inks(const std::vector<synth::corpus::Record>& records) {
  std::vector<ink::Ink> out;
  for (const auto& r : records) out.push_back(synth::corpus::ink_from_record(r));
  return out;
}

void save_figure(const std::vector<ink::Ink>& rows, const std::string& path) {
  std::vector<ink::Ink> placed = rows;
  std::vector<ink::SvgLayer> layers;
  for (size_t i = 0; i < placed.size(); ++i) ink::translate(placed[i], 0, double(i + 1) * 4 * kXh);
  for (const ink::Ink& l : placed) layers.push_back({&l, "#1a1a6e", 0.35, 1.0});
  ink::save_svg(ink::to_svg(layers), path);
}

struct Cell {  // one condition's totals over the writers
  double distance = 0;
  size_t edits = 0, chars = 0, n = 0;
  double seconds = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string model_path = synth::rnn::default_model_path(), corpus = "/work/corpus",
              out = "/tmp/style-bench", figure;
  size_t n_writers = 3, n_eval = 8;
  // Lines kept for adaptation before the evaluation lines; 0: the largest size. Giving the same
  // pool to runs of different --sizes makes their cells the same as one run's (run in parallel).
  size_t pool_size = 0;
  std::vector<size_t> sizes = {5, 10, 20};
  int steps = -1, threads = 2;  // steps -1: AdaptOptions' default
  bool do_ocr = true;
  synth::rnn::AdaptOptions tuning;  // the post-training settings (defaults: penscript adapt's)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--model")
      model_path = next();
    else if (a == "--corpus")
      corpus = next();
    else if (a == "--writers")
      n_writers = std::stoul(next());
    else if (a == "--sizes")
      sizes = parse_list(next());
    else if (a == "--eval")
      n_eval = std::stoul(next());
    else if (a == "--steps")
      steps = std::stoi(next());
    else if (a == "--threads")
      threads = std::stoi(next());
    else if (a == "--out")
      out = next();
    else if (a == "--figure")
      figure = next();
    else if (a == "--no-ocr")
      do_ocr = false;
    else if (a == "--train")
      tuning.trainable = synth::rnn::parse_trainable(next());
    else if (a == "--lr")
      tuning.learning_rate = std::stod(next());
    else if (a == "--l2-sp")
      tuning.l2_sp = std::stod(next());
    else if (a == "--rehearsal")
      tuning.rehearsal = std::stoul(next());
    else if (a == "--pool")
      pool_size = std::stoul(next());
    else if (a == "--patience")
      tuning.patience = std::stoi(next());
    else {
      std::cerr << "usage: style_bench [--model FILE] [--corpus DIR] [--writers N] [--sizes "
                   "5,10,20] [--eval N] [--steps N] [--threads N] [--out DIR] [--figure FILE.svg] "
                   "[--no-ocr] [--train output|top|all] [--lr X] [--l2-sp X] [--rehearsal N] "
                   "[--patience N] [--pool N]\n";
      return 2;
    }
  }
  setenv("OMP_THREAD_LIMIT", "1", 0);  // tesseract's threads only contend on a busy machine
  try {
    ::mkdir(out.c_str(), 0755);
    const synth::rnn::ModelFile model = synth::rnn::load_model_file(model_path);
    const auto training = model.header.value("training", nlohmann::json::object());
    std::cout << "model " << model_path << ": step " << training.value("steps", 0) << ", valid "
              << training.value("valid_nats_per_point", 0.0) << " nats/point\n"
              << "post-training: --train " << synth::rnn::trainable_name(tuning.trainable)
              << " --lr " << tuning.learning_rate << " --steps "
              << (steps >= 0 ? steps : tuning.steps) << " --l2-sp " << tuning.l2_sp
              << " --rehearsal " << tuning.rehearsal << " --patience " << tuning.patience << "\n";
    const synth::corpus::Meta meta = synth::corpus::read_meta(corpus + "/meta.json");
    // Which of this corpus's fonts the network never saw: not in its training corpus's fonts
    // (bench/style/heldout holds such a font; run.sh --heldout-font makes a corpus of it).
    const auto pretrained = training.value("corpus", nlohmann::json::object())
                                .value("fonts", std::vector<std::string>{});
    std::vector<std::string> unseen;
    for (const std::string& f : meta.fonts)
      if (std::find(pretrained.begin(), pretrained.end(), f) == pretrained.end())
        unseen.push_back(f);
    if (!unseen.empty()) {
      std::cout << "note: fonts the network was never trained on:";
      for (const auto& f : unseen) std::cout << " " << f;
      std::cout << "\n";
    } else if (!meta.holdout_font.empty()) {
      std::cout << "note: the corpus holds out the font " << meta.holdout_font << "\n";
    } else {
      std::cout
          << "note: every font of this corpus was in pretraining: only held-out writers "
             "are measured (bash bench/style/run.sh --heldout-font for a font it never saw)\n";
    }
    const size_t max_size = std::max(pool_size, *std::max_element(sizes.begin(), sizes.end()));
    const std::set<int> ids(meta.valid_writers.begin(), meta.valid_writers.end());
    std::map<int, Writer> writers = read_writers(corpus, ids, model, max_size + n_eval);

    // The population: every held-out writer's mean features on its evaluation lines.
    std::vector<style_bench::Features> means;
    std::vector<Writer*> chosen;
    std::set<std::string> fonts;
    for (auto& [id, w] : writers) {
      if (w.lines.size() < max_size + n_eval) continue;
      const std::vector<synth::corpus::Record> eval(w.lines.end() - std::ptrdiff_t(n_eval),
                                                    w.lines.end());
      means.push_back(style_bench::mean_features(inks(eval), kXh));
      // Bench writers of different fonts first (more different hands).
      if (chosen.size() < n_writers && fonts.insert(w.font).second) chosen.push_back(&w);
    }
    for (auto& [id, w] : writers)
      if (chosen.size() < n_writers && w.lines.size() >= max_size + n_eval &&
          std::find(chosen.begin(), chosen.end(), &w) == chosen.end())
        chosen.push_back(&w);
    if (means.size() < 3)
      throw std::runtime_error("fewer than 3 held-out writers with enough lines");
    const style_bench::Features spread = style_bench::writer_spread(means);
    std::cout << "writer spread over " << means.size() << " held-out writers:";
    for (size_t k = 0; k < style_bench::kFeatures; ++k)
      std::cout << " " << style_bench::kFeatureNames[k] << " " << spread[k];
    std::cout << "\n\n| writer | lines | condition | style distance | CER | adapt s | held-out "
                 "nats/pt before -> after (best step) |\n|---|---:|---|---:|---:|---:|---|\n";

    auto engine = synth::rnn::make_rnn_engine(model_path, threads);
    std::map<std::string, Cell> totals;
    double self_total = 0;
    ink::Ink fig_own, fig_base, fig_primed, fig_adapted;
    for (Writer* w : chosen) {
      const std::vector<synth::corpus::Record> eval(w->lines.end() - std::ptrdiff_t(n_eval),
                                                    w->lines.end());
      std::vector<std::string> texts;
      for (const auto& r : eval) texts.push_back(r.text);
      const style_bench::Features own = style_bench::mean_features(inks(eval), kXh);
      // The floor: the writer's own pool lines against its evaluation lines.
      const std::vector<synth::corpus::Record> pool(w->lines.begin(),
                                                    w->lines.begin() + std::ptrdiff_t(n_eval));
      const double self =
          style_bench::style_distance(style_bench::mean_features(inks(pool), kXh), own, spread);
      self_total += self;
      const std::string tag = "w" + std::to_string(w->id);
      auto measure = [&](const std::string& condition, size_t n, const synth::Options& o,
                         double adapt_s, const std::string& note) {
        const std::vector<ink::Ink> lines = engine->write_lines(texts, o);
        const double d =
            style_bench::style_distance(style_bench::mean_features(lines, kXh), own, spread);
        std::pair<size_t, size_t> c{0, 0};
        if (do_ocr) c = cer_counts(lines, out, tag + "-" + condition + std::to_string(n));
        Cell& cell = totals[condition + (n ? " " + std::to_string(n) : std::string())];
        cell.distance += d;
        cell.edits += c.first;
        cell.chars += c.second;
        cell.seconds += adapt_s;
        ++cell.n;
        std::cout << "| " << w->id << " (" << w->font << ") | " << (n ? std::to_string(n) : "-")
                  << " | " << condition << " | " << std::fixed << std::setprecision(2) << d << " | "
                  << (do_ocr ? std::to_string(100.0 * double(c.first) / double(c.second)) + " %"
                             : "-")
                  << " | " << (adapt_s > 0 ? std::to_string(int(adapt_s)) : "-") << " | " << note
                  << " |" << std::endl;
        return lines;
      };
      synth::Options o;
      o.seed = 11;
      o.style = "none";
      const auto base_lines = measure("pretrained", 0, o, 0, "");
      // The ceiling for legibility: the writer's own evaluation lines through the same OCR.
      std::string own_cer;
      if (do_ocr) {
        const auto c = cer_counts(inks(eval), out, tag + "-own");
        Cell& cell = totals["the writer's own lines"];
        cell.distance += self;
        cell.edits += c.first;
        cell.chars += c.second;
        ++cell.n;
        own_cer = std::to_string(100.0 * double(c.first) / double(c.second)) + " %";
      }
      std::cout << "| " << w->id << " | - | the writer's own lines (floor) | " << self << " | "
                << own_cer << " | | |" << std::endl;
      for (size_t n : sizes) {
        std::vector<synth::rnn::StyleSample> samples;
        for (size_t i = 0; i < n; ++i) {
          synth::rnn::StyleSample s;
          s.text = w->lines[i].text;
          s.ink = synth::corpus::ink_from_record(w->lines[i]);
          s.x_height = kXh;
          s.label = tag + " line " + std::to_string(i);
          samples.push_back(s);
        }
        synth::rnn::AdaptOptions ao = tuning;
        ao.model_path = model_path;
        ao.style = "bench-" + tag + "-" + std::to_string(n);
        ao.output = out + "/" + ao.style + ".psstyle";
        if (steps >= 0) ao.steps = steps;
        ao.threads = threads;
        const synth::rnn::AdaptResult r = synth::rnn::adapt_style(ao, samples);
        // Priming alone: the same line the style primes with, through the base network.
        size_t prime_at = 0;
        for (size_t i = 0; i < n; ++i)
          if (samples[i].text == r.priming_text) prime_at = i;
        ink::Ink prime_ink = samples[prime_at].ink;
        prime_ink.text = samples[prime_at].text;
        const std::string prime_path = out + "/" + ao.style + "-priming.json";
        ink::save_json(prime_ink, prime_path);
        o.style = prime_path;
        const auto primed = measure("primed", n, o, 0, "");
        o.style = ao.output;
        std::ostringstream note;
        note << std::fixed << std::setprecision(3) << r.heldout_before << " -> " << r.heldout_after
             << " (" << r.best_step << " of " << r.steps << ")";
        if (ao.rehearsal > 0)
          note << "; rehearsal " << r.rehearsal_before << " -> " << r.rehearsal_after;
        const auto adapted = measure("adapted", n, o, r.seconds, note.str());
        if (w == chosen.front() && n == max_size) {
          fig_own = synth::corpus::ink_from_record(eval.front());
          fig_base = base_lines.front();
          fig_primed = primed.front();
          fig_adapted = adapted.front();
        }
      }
    }
    std::cout << "\nmean over " << chosen.size()
              << " writers (the writers' own lines: " << std::setprecision(2)
              << self_total / double(chosen.size())
              << "; two different writers: about 1.4)\n\n| condition | style distance | CER | "
                 "adapt s |\n|---|---:|---:|---:|\n";
    for (const auto& [name, c] : totals)
      std::cout << "| " << name << " | " << c.distance / double(c.n) << " | "
                << (do_ocr && c.chars
                        ? std::to_string(100.0 * double(c.edits) / double(c.chars)) + " %"
                        : "-")
                << " | " << (c.seconds > 0 ? std::to_string(int(c.seconds / double(c.n))) : "-")
                << " |\n";
    if (!figure.empty() && !fig_own.strokes.empty()) {
      save_figure({fig_own, fig_base, fig_primed, fig_adapted}, figure);
      std::cout << "\nfigure " << figure << ": writer " << chosen.front()->id
                << "'s own line, the pretrained network, primed, post-trained on " << max_size
                << " lines (top to bottom): \"" << fig_own.text << "\"\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "style_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
