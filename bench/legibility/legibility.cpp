// legibility_bench: how readable the font engine's handwriting is, as Tesseract's character error
// rate (CER) on a fixed set of sentences, per font, with the human variation off and on; and how
// fast the corpus is generated. Fixed rendering (notes/handwriting.md): black 2 px lines, 40 px
// line height (3 x-heights), rasterised with rsvg-convert, read with `tesseract --psm 13`.
//
//   legibility_bench [--out DIR] [--fonts A,B] [--sentences N] [--corpus-lines N] [--figure SVG]
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "ink/ink_svg.h"
#include "ocr.h"
#include "sentences.h"
#include "synth/corpus/generate.h"
#include "synth/font/font_engine.h"
#include "synth/font/font_library.h"

namespace {

using legibility::kSentences;

// A few lines from several writers, for the README.
void write_figure(const std::string& path) {
  synth::font::FontEngine engine;
  const std::vector<std::pair<std::string, std::string>> writers = {
      {"HersheyScripts,writer=3", "Dear Anna, thank you for the lovely flowers."},
      {"EMSAllure,writer=11", "The quick brown fox jumps over the lazy dog."},
      {"EMSReadabilityItalic,writer=7", "Meet me at the station at 12:30 on Monday!"},
      {"HersheyCursive,writer=21", "Please write back soon - with love, Sam"},
      {"EMSDelight,writer=5", "milk, eggs, bread & coffee ($14.20)"}};
  const std::vector<std::string> colors = {"#1a1a6e", "#6e1a1a", "#1a5e2a", "#4a1a6e", "#222222"};
  std::vector<ink::Ink> all;
  double y = 0;
  for (size_t i = 0; i < writers.size(); ++i) {
    synth::Options o;
    o.style = writers[i].first;
    o.seed = 42;
    ink::Ink line = engine.write_line(writers[i].second, o);
    ink::translate(line, 0, y);
    y += 10;
    all.push_back(line);
  }
  std::vector<ink::SvgLayer> layers;
  for (size_t i = 0; i < all.size(); ++i)
    layers.push_back({&all[i], colors[i % colors.size()], 0.3, 1.0});
  ink::save_svg(ink::to_svg(layers), path);
  std::cout << "figure: " << path << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "/tmp/penscript-legibility", figure;
  std::vector<std::string> fonts;
  size_t sentences = 12, corpus_lines = 2000;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out")
      out = next();
    else if (a == "--fonts")
      fonts = synth::font::split_font_list(next());
    else if (a == "--sentences")
      sentences = std::stoul(next());
    else if (a == "--corpus-lines")
      corpus_lines = std::stoul(next());
    else if (a == "--figure")
      figure = next();
    else {
      std::cerr
          << "usage: legibility_bench [--out DIR] [--fonts A,B] [--sentences N] [--corpus-lines N] "
             "[--figure out.svg]\n";
      return 2;
    }
  }
  // Tesseract's own threads only contend with each other on a busy machine.
  setenv("OMP_THREAD_LIMIT", "1", 0);
  try {
    if (!figure.empty()) {
      write_figure(figure);
      return 0;
    }
    ::mkdir(out.c_str(), 0755);
    if (fonts.empty()) fonts = synth::font::shipped_font_names();
    sentences = std::min(sentences, kSentences.size());
    synth::font::FontEngine engine;
    std::cout << "| font | CER variation off | CER variation on |\n|---|---:|---:|\n";
    double total[2] = {0, 0};
    for (const std::string& font : fonts) {
      double rate[2];
      for (int on = 0; on < 2; ++on) {
        legibility::CerTally tally;
        for (size_t i = 0; i < sentences; ++i) {
          synth::Options o;
          o.seed = 100 + i;
          o.style = on ? font + ",writer=" + std::to_string(i) : font + ",plain";
          o.bias = on ? synth::kDefaultBias : 100;  // the usual variation, or none
          ink::Ink ink = engine.write_line(kSentences[i], o);
          tally.add(kSentences[i],
                    legibility::ocr(ink, o.x_height_mm, out,
                                    font + (on ? "-on-" : "-off-") + std::to_string(i)));
        }
        rate[on] = tally.percent();
        total[on] += rate[on];
      }
      std::cout << "| " << font << " | " << std::fixed << std::setprecision(1) << rate[0] << " % | "
                << rate[1] << " % |" << std::endl;
    }
    std::cout << "| mean | " << total[0] / fonts.size() << " % | " << total[1] / fonts.size()
              << " % |\n";
    if (corpus_lines > 0) {
      synth::corpus::CorpusOptions co;
      co.out_dir = out + "/corpus";
      co.lines = corpus_lines;
      co.writers = 100;
      auto stats = synth::corpus::generate_corpus(co);
      std::cout << "\ncorpus: " << corpus_lines << " lines in " << std::setprecision(2)
                << stats.seconds << " s = " << std::setprecision(0) << stats.lines_per_second()
                << " lines/s (one thread), " << stats.points / corpus_lines << " points per line\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "legibility_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
