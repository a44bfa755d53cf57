// The network's benchmark: sampling speed (ms per character, one line on one thread and a page of
// 30 lines on two), the share of runaway lines per bias, and legibility as Tesseract CER per bias
// next to the font engine on the same sentences. Fixed rendering as bench/legibility: black 2 px
// lines, 40 px line height (3 x-heights), rsvg-convert, `tesseract --psm 13`.
//   rnn_bench [--model FILE] [--out DIR] [--sentences N] [--biases 0.25,0.75,1.5] [--style S]
//             [--writer random|N] [--piece-chars N]
//             [--figures DIR] [--threads 2] [--runs 3] [--runaway-lines 150] [--cer-seeds 1]
//             [--show-ocr] [--no-ocr] [--speed-only]
// --speed-only stops after the speed table (bench/rnn/run.sh --baseline-commit runs it in turn with
// an older commit's rnn_bench).
#include <sys/stat.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ink/ink_svg.h"
#include "ocr.h"
#include "rnn_speed.h"
#include "sentences.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/sampler.h"
#include "synth/rnn/style.h"
#ifdef RNN_BENCH_HAVE_FONT
#include "synth/font/font_engine.h"
#endif

namespace {

using legibility::kSentences;
const std::string kLine75 =
    "The quick brown fox jumps over the lazy dog while five boxing wizards jump.";

// The CER over the sentences written with `seeds` seeds from o.seed on: one seed is 15 lines,
// too few to tell two checkpoints 5 points apart, so comparisons use several.
double cer_percent(synth::Engine& engine, const std::vector<std::string>& sentences,
                   synth::Options o, const std::string& dir, const std::string& tag, int seeds,
                   bool show) {
  legibility::CerTally tally;
  const uint64_t first = o.seed;
  for (int s = 0; s < seeds; ++s) {
    o.seed = first + uint64_t(s);
    const auto lines = engine.write_lines(sentences, o);
    for (size_t i = 0; i < sentences.size(); ++i) {
      const std::string name = tag + "-" + (s ? std::to_string(s) + "-" : "") + std::to_string(i);
      const std::string read = legibility::ocr(lines[i], o.x_height_mm, dir, name);
      if (show) std::cout << "  " << tag << " seed " << o.seed << ": \"" << read << "\"\n";
      tally.add(sentences[i], read);
    }
  }
  return tally.percent();
}

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(std::stod(item));
  return out;
}

// Lines stacked as a page figure, four x-heights apart (the network's lines wander a little).
void save_figure(const std::vector<ink::Ink>& lines, const std::vector<std::string>& labels,
                 double x_height_mm, const std::string& path) {
  std::vector<ink::Ink> placed = lines;
  std::vector<ink::SvgLayer> layers;
  for (size_t i = 0; i < placed.size(); ++i) {
    ink::translate(placed[i], 0, double(i + 1) * 4.0 * x_height_mm);
  }
  for (const ink::Ink& l : placed) layers.push_back({&l, "#1a1a6e", 0.35, 1.0});
  (void)labels;
  ink::save_svg(ink::to_svg(layers), path);
  legibility::run("rsvg-convert -b white -z 4 -o '" + path.substr(0, path.size() - 4) + ".png' '" +
                  path + "' 2>/dev/null");
}

}  // namespace

int main(int argc, char** argv) {
  std::string model = synth::rnn::default_model_path(), out = "/tmp/rnn-bench", figures, style,
              writer;
  std::vector<double> biases = {0.25, 0.75, 1.5};
  size_t sentences = 15;
  size_t runaway_lines = 150;
  size_t piece_chars = synth::rnn::kPieceChars;  // 0: every line whole
  int threads = 2, runs = 3, cer_seeds = 1;
  bool do_ocr = true, show_ocr = false, speed_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--model")
      model = next();
    else if (a == "--out")
      out = next();
    else if (a == "--sentences")
      sentences = std::stoul(next());
    else if (a == "--biases")
      biases = parse_list(next());
    else if (a == "--style")
      style = next();
    else if (a == "--writer")
      writer = next();
    else if (a == "--piece-chars")
      piece_chars = std::stoul(next());
    else if (a == "--figures")
      figures = next();
    else if (a == "--threads")
      threads = std::stoi(next());
    else if (a == "--runaway-lines")
      runaway_lines = std::stoul(next());
    else if (a == "--runs")
      runs = std::stoi(next());
    else if (a == "--cer-seeds")
      cer_seeds = std::max(1, std::stoi(next()));
    else if (a == "--show-ocr")
      show_ocr = true;
    else if (a == "--no-ocr")
      do_ocr = false;
    else if (a == "--speed-only")
      speed_only = true;
    else {
      std::cerr << "usage: rnn_bench [--model FILE] [--out DIR] [--sentences N] [--biases a,b,c] "
                   "[--style S] [--writer random|N] [--piece-chars N] [--figures DIR] [--threads "
                   "T] [--runs R] "
                   "[--runaway-lines N] "
                   "[--cer-seeds N] [--show-ocr] [--no-ocr] [--speed-only]\n";
      return 2;
    }
  }
  setenv("OMP_THREAD_LIMIT", "1", 0);  // tesseract's threads only contend on a busy machine
  try {
    ::mkdir(out.c_str(), 0755);
    const synth::rnn::ModelFile file = synth::rnn::load_model_file(model);
    const synth::rnn::Sampler sampler(file, model);
    const auto& training = file.header.value("training", nlohmann::json::object());
    std::cout << "model " << model << ": " << file.header.at("layers") << " x "
              << file.header.at("hidden") << ", step " << training.value("steps", 0) << ", valid "
              << training.value("valid_nats_per_point", 0.0) << " nats/point\n";
    const synth::rnn::Priming priming =
        synth::rnn::load_style(style, sampler.info(), synth::rnn::model_resampling(file),
                               synth::rnn::default_style_path(model));
    const synth::rnn::Priming* prime = priming.line.offsets.empty() ? nullptr : &priming;
    sentences = std::min(sentences, kSentences.size());
    const std::vector<std::string> texts(kSentences.begin(),
                                         kSentences.begin() + std::ptrdiff_t(sentences));

    // Speed: one 75-character line on one thread, and a page of 30 lines, each the best of
    // `runs`.
    std::vector<std::string> page;
    for (size_t i = 0; i < 30; ++i) page.push_back(kSentences[i % kSentences.size()]);
    const rnn_bench::SpeedReport speed =
        rnn_bench::measure_speed(sampler, page, kLine75, prime, threads, runs);
    rnn_bench::print_speed(std::cout, speed);
    if (speed_only) return 0;
    std::cout << std::defaultfloat << std::setprecision(3);
    auto engine = synth::rnn::make_rnn_engine(model, threads, piece_chars);
    synth::rnn::SampleOptions so;
    so.threads = threads;
    so.style = synth::rnn::writer_style(file, sampler.info(), writer, 1);  // as the engine

    // Runaway share per bias: the sentences again and again, each line its own random stream.
    std::vector<std::string> many;
    for (size_t i = 0; i < runaway_lines; ++i) many.push_back(kSentences[i % kSentences.size()]);
    std::cout
        << "\n| bias | lines | lines retried | runaway after retries |\n|---:|---:|---:|---:|\n";
    for (double b : biases) {
      so.bias = b;
      so.seed = 7;
      const auto lines = sampler.sample(many, so, prime);
      size_t retried = 0, runaway = 0;
      for (const auto& l : lines) {
        retried += l.retries > 0;
        runaway += l.runaway;
      }
      std::cout << "| " << b << " | " << lines.size() << " | "
                << 100.0 * double(retried) / double(lines.size()) << " % | "
                << 100.0 * double(runaway) / double(lines.size()) << " % |\n";
    }

    if (do_ocr) {
      std::cout << "\n| engine | bias | Tesseract CER |\n|---|---:|---:|\n";
      for (double b : biases) {
        synth::Options o;
        o.bias = b;
        o.seed = 100;
        o.style = style;
        o.writer = writer;
        std::cout << "| rnn | " << b << " | "
                  << cer_percent(*engine, texts, o, out, "rnn-" + std::to_string(b), cer_seeds,
                                 show_ocr)
                  << " % |" << std::endl;
      }
#ifdef RNN_BENCH_HAVE_FONT
      synth::font::FontEngine font;
      synth::Options o;
      o.seed = 100;
      std::cout << "| font (default style) | " << o.bias << " | "
                << cer_percent(font, texts, o, out, "font", cer_seeds, show_ocr) << " % |"
                << std::endl;
#endif
    }

    if (!figures.empty()) {
      const std::string sentence = "Thank you for the lovely flowers";
      std::vector<ink::Ink> rows;
      for (double b : {0.1, 0.75, 2.0}) {
        synth::Options o;
        o.bias = b;
        o.seed = 3;
        o.style = style;
        o.writer = writer;
        rows.push_back(engine->write_line(sentence, o));
      }
      save_figure(rows, {}, 2.5, figures + "/rnn-biases.svg");
      synth::Options o;
      o.seed = 5;
      o.style = style;
      o.writer = writer;
      const std::vector<std::string> paragraph = {
          "Dear Anna,", "thank you for the lovely flowers,", "they brighten the whole room.",
          "See you on Monday at the station,", "with love, Sam"};
      save_figure(engine->write_lines(paragraph, o), {}, 2.5, figures + "/rnn-paragraph.svg");
      std::cout << "\nfigures: " << figures << "/rnn-biases.svg, " << figures
                << "/rnn-paragraph.svg (and .png)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "rnn_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
