// Human-likeness and legibility of the handwriting sources side by side (issue 19, "Measured
// honestly"): network model files, the font engine, and the UNIPEN corpus's test writers.
//   humanlike_bench [--models [LABEL=]FILE,...] [--corpus DIR] [--lines N] [--seed S] [--out DIR]
//                   [--biases 0.25,0.75,1.5] [--bias B] [--style S] [--sentences FILE]
//                   [--figures DIR] [--no-ocr] [--split test|valid] [--writer random|N]
// What each number means: docs/benchmarks.md, "Human-likeness".
#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare.h"
#include "eval_set.h"
#include "figure.h"
#include "line_features.h"
#include "lines.h"
#include "ocr.h"
#include "report.h"
#include "sentences.h"
#include "sources.h"
#include "synth/corpus/text_gen.h"

namespace {

using namespace humanlike;
using nlohmann::json;

struct Args {
  std::vector<std::string> models;
  std::string corpus = "out/unipen-corpus", out = "/tmp/humanlike-bench", figures, style;
  std::string writer;  // Options::writer for the networks: "random" is a new hand per document
  std::string sentences = HUMANLIKE_SENTENCES;
  std::string people_split =
      "test";  // whose lines are people's: the test writers, or valid (tuning)
  size_t lines = 60;
  uint64_t seed = 1;
  std::vector<double> biases = {0.25, 0.75, 1.5};
  double bias = synth::kDefaultBias;  // the human-likeness lines' bias (the engines' default)
  bool ocr = true;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
      return argv[++i];
    };
    if (k == "--models")
      a.models = split(next());
    else if (k == "--corpus")
      a.corpus = next();
    else if (k == "--lines")
      a.lines = std::stoul(next());
    else if (k == "--seed")
      a.seed = std::stoull(next());
    else if (k == "--out")
      a.out = next();
    else if (k == "--figures")
      a.figures = next();
    else if (k == "--style")
      a.style = next();
    else if (k == "--sentences")
      a.sentences = next();
    else if (k == "--writer")
      a.writer = next();
    else if (k == "--bias")
      a.bias = std::stod(next());
    else if (k == "--no-ocr")
      a.ocr = false;
    else if (k == "--split") {
      a.people_split = next();
      if (a.people_split != "test" && a.people_split != "valid")
        throw std::invalid_argument("--split is test (evaluation) or valid (tuning)");
    } else if (k == "--biases") {
      a.biases.clear();
      for (const std::string& b : split(next())) a.biases.push_back(std::stod(b));
    } else {
      throw std::invalid_argument("unknown option " + k);
    }
  }
  if (a.models.empty()) throw std::invalid_argument("--models FILE[,FILE] is required");
  return a;
}

std::vector<Features> features_of(const std::vector<Line>& lines, double xh) {
  std::vector<Features> out;
  for (const Line& l : lines) out.push_back(line_features(l.ink, xh));
  return out;
}

// Every text the networks could have learned from or been tuned on.
std::vector<std::string> known_texts(const std::string& corpus) {
  std::vector<std::string> texts = synth::corpus::TextGenerator::fixed_texts();
  texts.insert(texts.end(), legibility::kSentences.begin(), legibility::kSentences.end());
  for (const char* part : {"train", "valid", "test"})
    for (const auto& r : synth::corpus::read_corpus(corpus + "/" + part + ".jsonl"))
      texts.push_back(r.text);
  return texts;
}

// Tesseract's CER over `lines` of `texts`, each rendered as bench/legibility renders every line.
double cer(const std::vector<ink::Ink>& lines, const std::vector<std::string>& texts, double xh,
           const std::string& dir, const std::string& tag) {
  legibility::CerTally tally;
  for (size_t i = 0; i < lines.size(); ++i)
    tally.add(texts[i], legibility::ocr(lines[i], xh, dir, tag + "-" + std::to_string(i)));
  return tally.percent();
}

double cpu_seconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

json quartiles_json(const std::array<Quartiles, kFeatures>& q) {
  json j;
  for (size_t k = 0; k < kFeatures; ++k)
    j[kFeatureNames[k]] = q[k].n ? json{q[k].q1, q[k].median, q[k].q3} : json(nullptr);
  return j;
}

json separation_json(const Separation& s) {
  return {{"accuracy", s.accuracy}, {"low", s.low}, {"high", s.high}, {"features", s.features}};
}

// 1. Human-likeness: each source's lines of the people's texts, their features' quartiles and
// how often the classifier tells them from people's; the people's halves as the baseline.
json measure_likeness(const std::vector<Line>& people, std::vector<Source>& sources,
                      const synth::Options& o, uint64_t seed,
                      std::vector<std::vector<Line>>& generated) {
  std::vector<int> writers;
  for (const Line& l : people) writers.push_back(l.writer);
  const std::vector<Features> people_f = features_of(people, o.x_height_mm);
  json likeness = {{"people", {{"quartiles", quartiles_json(feature_quartiles(people_f))}}}};
  likeness["people"]["halves_by_writer"] = separation_json(halves(people_f, writers, 20, 5, seed));
  likeness["people"]["halves_by_line"] =
      separation_json(halves(people_f, writers, 20, 5, seed, false));
  for (Source& s : sources) {
    synth::Options so = o;
    if (s.model.empty()) so.style = "";  // the font engine's own default writer per seed
    generated.push_back(write_like(*s.engine, people, so, seed));
    const std::vector<Features> f = features_of(generated.back(), o.x_height_mm);
    likeness[s.name] = {{"quartiles", quartiles_json(feature_quartiles(f))},
                        {"told_apart", separation_json(tell_apart(people_f, f, writers, 5, seed))}};
  }
  return likeness;
}

// 2. Legibility and speed: the evaluation sentences at each bias on one thread, their CER, the
// runaway share, ms per character; the people's own lines' CER as the ceiling.
json measure_legibility(std::vector<Source>& sources, const std::vector<std::string>& sentences,
                        const std::vector<Line>& people, const Args& a, const synth::Options& o) {
  size_t chars = 0;
  for (const std::string& t : sentences) chars += t.size();
  json legible;
  for (Source& s : sources) {
    json row;
    for (double b : a.biases) {
      synth::Options so = o;
      so.bias = b;
      so.seed = a.seed;
      if (s.model.empty()) so.style = "";
      const auto wall0 = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      const std::vector<ink::Ink> ink = s.engine->write_lines(sentences, so);
      const double cpu = cpu_seconds() - cpu0;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      std::ostringstream key;
      key << b;
      json entry = {{"ms_per_char_wall", 1000 * wall / double(chars)},
                    {"ms_per_char_cpu", 1000 * cpu / double(chars)}};
      if (a.ocr)
        entry["cer_percent"] = cer(ink, sentences, o.x_height_mm, a.out, s.name + "-" + key.str());
      if (s.sampler) {
        const Runaway r = count_runaway(s, sentences, b, a.seed);
        entry["runaway"] = r.runaway;
        entry["retried"] = r.retried;
        entry["runaway_of"] = r.lines;
      }
      row[key.str()] = entry;
    }
    legible[s.name] = row;
  }
  if (a.ocr) {
    std::vector<ink::Ink> ink;
    std::vector<std::string> texts;
    for (const Line& l : people) ink.push_back(l.ink), texts.push_back(l.ink.text);
    legible["people"] = {{"cer_percent", cer(ink, texts, o.x_height_mm, a.out, "people")},
                         {"lines", people.size()}};
  }
  return legible;
}

// 3. The picture: the first picked line of words (20 to 45 characters, mostly letters: some test
// lines are rows of symbols), by its writer and each source. Returns the SVG's path.
std::string save_picture(const std::vector<Line>& people, const std::vector<Source>& sources,
                         const std::vector<std::vector<Line>>& generated, double xh,
                         const std::string& dir, const std::string& whose) {
  const auto wordy = [](const std::string& t) {
    const auto letters = std::count_if(t.begin(), t.end(),
                                       [](unsigned char c) { return std::isalpha(c) || c == ' '; });
    return t.size() >= 20 && t.size() <= 45 && double(letters) >= 0.9 * double(t.size());
  };
  size_t pick = 0;
  for (size_t i = 0; i < people.size(); ++i)
    if (wordy(people[i].ink.text)) {
      pick = i;
      break;
    }
  std::vector<ink::Ink> rows = {people[pick].ink};
  std::vector<std::string> labels = {"a " + whose + " writer (UNIPEN writer " +
                                     std::to_string(people[pick].writer) + ")"};
  for (size_t k = 0; k < sources.size(); ++k) {
    rows.push_back(generated[k][pick].ink);
    labels.push_back(sources[k].name);
  }
  const std::string path = dir + "/humanlike-lines.svg";
  save_rows(rows, labels, xh, path);
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_THREAD_LIMIT", "1", 0);  // tesseract's threads only contend on a busy machine
  try {
    const Args a = parse(argc, argv);
    // Both folders now, not after minutes of sampling: --figures docs/images-new must not fail
    // at the end.
    for (const std::string& dir : {a.out, a.figures})
      if (!dir.empty()) std::filesystem::create_directories(dir);
    const synth::corpus::Meta meta = synth::corpus::read_meta(a.corpus + "/meta.json");
    const double xh = meta.x_height_mm > 0 ? meta.x_height_mm : 2.5;
    json report = {{"seed", a.seed},
                   {"corpus", a.corpus},
                   {"x_height_mm", xh},
                   {"bias", a.bias},
                   {"split", a.people_split},
                   {"writer", a.writer},
                   {"style", a.style.empty() ? "(engine default)" : a.style}};

    // The evaluation sentences must be new to every network: refuse to measure otherwise.
    const std::vector<std::string> sentences = read_sentences(a.sentences);
    const std::vector<std::string> seen = seen_in(sentences, known_texts(a.corpus));
    if (!seen.empty()) {
      for (const std::string& s : seen) std::cerr << "already in a training text: " << s << "\n";
      return 1;
    }
    std::cout << sentences.size()
              << " evaluation sentences, none in the corpus's texts, the "
                 "generator's fixed texts or the tuning sentences\n";

    std::vector<Source> sources;
    for (size_t i = 0; i < a.models.size(); ++i)
      sources.push_back(network_source(a.models[i], i, a.style));
    sources.push_back(font_source());
    for (const Source& s : sources)
      if (!s.model.empty())
        std::cout << s.name << ": " << s.model << ", step " << s.step << ", valid " << s.valid_nats
                  << " nats/point, style " << (s.style.empty() ? "none" : s.style) << "\n";

    // People: the test (or, to tune, the valid) writers' lines that every source can write, up to
    // 64 characters (what the networks were trained on).
    const auto writable = [&](const std::string& text) {
      for (const Source& s : sources)
        if (!s.engine->unsupported(text).empty()) return false;
      return true;
    };
    const std::vector<Line> people =
        pick_lines(synth::corpus::read_corpus(a.corpus + "/" + a.people_split + ".jsonl"), a.lines,
                   64, meta.rate_hz > 0 ? meta.rate_hz : 40, a.seed, writable);
    report["lines"] = people.size();

    synth::Options o;
    o.x_height_mm = xh;
    o.bias = a.bias;
    o.style = a.style;
    o.writer = a.writer;
    std::vector<std::vector<Line>> generated;
    report["humanlike"] = measure_likeness(people, sources, o, a.seed, generated);
    report["legibility"] = measure_legibility(sources, sentences, people, a, o);
    if (!a.figures.empty() && !people.empty())
      report["figure"] = save_picture(people, sources, generated, xh, a.figures, a.people_split);
    for (const Source& s : sources)
      report["sources"].push_back({{"name", s.name},
                                   {"model", s.model},
                                   {"style", s.style},
                                   {"step", s.step},
                                   {"valid_nats", s.valid_nats}});

    std::ofstream(a.out + "/humanlike.json") << report.dump(2) << "\n";
    std::vector<std::string> names;
    for (const Source& s : sources) names.push_back(s.name);
    print_tables(std::cout, report, names);
    std::cout << "\nJSON: " << a.out << "/humanlike.json\n";
  } catch (const std::exception& e) {
    std::cerr << "humanlike_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
