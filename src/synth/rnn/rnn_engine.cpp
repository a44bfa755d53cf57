#include "synth/rnn/rnn_engine.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "paths/data_dir.h"
#include "synth/font/font_engine.h"
#include "synth/rnn/line_ink.h"
#include "synth/rnn/line_plan.h"
#include "synth/rnn/sampler.h"
#include "synth/rnn/style.h"
#include "synth/rnn/style_file.h"
#include "synth/rnn/symbol_fallback.h"

namespace synth::rnn {
namespace {

// The font the symbols come from: upright, single-line, with every printable character; "plain"
// adds no writer's slant or spacing habits (the network's hand has its own).
constexpr const char* kFallbackFontStyle = "HersheyFutural,plain";

// The network $PENSCRIPT_MODEL names, or "" when it is unset or empty.
std::string model_from_environment() {
  const char* env = std::getenv("PENSCRIPT_MODEL");
  return env ? env : "";
}

class RnnEngine : public Engine {
 public:
  RnnEngine(const std::string& path, int threads, size_t piece_chars, std::string font_chars)
      : path_(path),
        base_(load(path)),
        sampler_(base_, path),
        resampling_(model_resampling(base_)),
        threads_(std::max(1, threads)),
        piece_chars_(piece_chars),
        font_chars_(std::move(font_chars)) {}

  std::string name() const override { return "rnn"; }

  std::string unsupported(const std::string& text) const override {
    return unknown_characters(sampler_.info().alphabet, text);
  }

  // The files load_styled() or load_style() would read for `style`.
  std::string style_revision(const std::string& style) const override {
    const std::string styled = find_style_file(style);
    if (!styled.empty()) return file_revision(styled);
    if (style == "none") return "";
    if (style.empty()) return file_revision(default_style_path(path_));
    return file_revision(style) + file_revision(styles_dir() + "/" + style + ".json");
  }

  std::vector<ink::Ink> write_lines(const std::vector<std::string>& lines,
                                    const Options& options) override {
    std::string bad;
    for (const std::string& line : lines)
      for (char c : unsupported(line))
        if (bad.find(c) == std::string::npos) bad.push_back(c);
    if (!bad.empty())
      throw UnsupportedText("the handwriting network cannot write: " + quoted(bad), bad);
    if (!(options.x_height_mm > 0) || options.x_height_mm > 1000)
      throw std::invalid_argument("x-height must be a positive size in millimetres");

    // A post-trained style brings its own network (the base with the adapted parameters).
    const Sampler* sampler = &sampler_;
    std::shared_ptr<const Styled> styled;
    Priming style;
    const std::string style_path = find_style_file(options.style);
    if (!style_path.empty()) {
      styled = load_styled(style_path);
      if (styled->sampler) sampler = styled->sampler.get();
      style = styled->priming;
    } else {
      style = load_style(options.style, sampler_.info(), resampling_, default_style_path(path_));
    }
    const Priming* priming = style.line.offsets.empty() ? nullptr : &style;
    SampleOptions so;
    so.style = writer_style(base_, sampler->info(), options.writer, options.writer_seed);
    if (so.style.empty() && styled) so.style = styled->style_vector;
    so.bias = options.bias;
    so.temperature = options.temperature;
    so.seed = options.seed;
    so.cancel = options.cancel;
    so.threads = threads_;

    // Every line's parts, the network's as one batch over the threads (line_plan.h).
    const LinePlan plan = plan_lines(lines, piece_chars_, font_chars_);
    std::vector<ink::Ink> written, symbols;
    if (!plan.network_texts.empty()) {
      const auto sampled = sampler->sample(plan.network_texts, so, priming, plan.stream_ids);
      for (size_t j = 0; j < sampled.size(); ++j) {
        ink::Ink ink = offsets_to_ink(sampled[j].offsets, options.x_height_mm,
                                      plan.network_texts[j], resampling_.points_per_second);
        place_on_baseline(ink, options.x_height_mm);
        written.push_back(std::move(ink));
      }
    }
    if (!plan.font_texts.empty()) {
      Options fo = options;
      fo.style = kFallbackFontStyle;
      symbols = font_.write_lines(plan.font_texts, fo);
    }
    return assemble_lines(lines, plan, std::move(written), std::move(symbols), options.x_height_mm);
  }

 private:
  struct Styled {
    Priming priming;
    std::unique_ptr<Sampler> sampler;  // null when the style kept the base network's parameters
    std::vector<float> style_vector;   // the writer's fitted style vector, if the style has one
  };

  // Loaded once per file (and again when the file changes: `penscript adapt` rewrote it).
  std::shared_ptr<const Styled> load_styled(const std::string& path) {
    if (!std::filesystem::exists(path))
      throw std::invalid_argument("the style file " + path + " does not exist");
    const auto stamp = std::filesystem::last_write_time(path);
    std::lock_guard<std::mutex> lock(styles_mutex_);
    auto it = styles_.find(path);
    if (it != styles_.end() && it->second.first == stamp) return it->second.second;
    const StyleFile file = load_style_file(path, base_);
    auto styled = std::make_shared<Styled>();
    styled->priming = file.priming;
    styled->style_vector = file.style_vector;
    if (!file.parameters.empty())
      styled->sampler = std::make_unique<Sampler>(apply_style(base_, file), path);
    styles_[path] = {stamp, styled};
    return styled;
  }

  static ModelFile load(const std::string& path) {
    if (!std::filesystem::exists(path)) {
      if (!path.empty() && path == model_from_environment())
        throw ModelError("the handwriting network " + path +
                         " that PENSCRIPT_MODEL names is missing; unset it for the shipped one");
      throw ModelError("the handwriting network " + path +
                       " is missing; train one with `penscript train` (docs/training.md) or set "
                       "PENSCRIPT_DATA to a folder with models/handwriting.psrnn");
    }
    return load_model_file(path);
  }
  static std::string quoted(const std::string& chars) {
    std::string s;
    for (char c : chars) s += std::string(s.empty() ? "" : " ") + "'" + c + "'";
    return s;
  }

  std::string path_;
  ModelFile base_;
  Sampler sampler_;
  Resampling resampling_;  // how the network's training lines were sampled
  int threads_;
  size_t piece_chars_;
  std::string font_chars_;  // written by font_ (symbol_fallback.h)
  font::FontEngine font_;
  std::mutex styles_mutex_;
  std::map<std::string, std::pair<std::filesystem::file_time_type, std::shared_ptr<const Styled>>>
      styles_;
};

}  // namespace

std::string default_model_path() {
  const std::string named = model_from_environment();
  return named.empty() ? paths::data_dir() + "/models/handwriting.psrnn" : named;
}

std::unique_ptr<Engine> make_rnn_engine() {
  return make_rnn_engine(default_model_path());
}

std::unique_ptr<Engine> make_rnn_engine(const std::string& model_path, int threads,
                                        size_t piece_chars, const std::string& font_chars) {
  return std::make_unique<RnnEngine>(model_path, threads, piece_chars, font_chars);
}

}  // namespace synth::rnn
