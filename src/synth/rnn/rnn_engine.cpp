#include "synth/rnn/rnn_engine.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "paths/data_dir.h"
#include "synth/rnn/line_ink.h"
#include "synth/rnn/line_pieces.h"
#include "synth/rnn/sampler.h"
#include "synth/rnn/style.h"
#include "synth/rnn/style_file.h"

namespace synth::rnn {
namespace {

// The gap between two pieces of a line when no piece has two words to measure the hand's own
// spacing by (line_pieces.h): the median word gap of the valid writers' lines, 1.1 x-heights.
constexpr double kPieceGapXHeights = 1.1;
// Piece k of line i samples from stream i + k * this (Sampler::sample's line_ids): apart from
// every line's own, whatever the document's length.
constexpr size_t kPieceStreamStride = size_t(1) << 32;

// The network $PENSCRIPT_MODEL names, or "" when it is unset or empty.
std::string model_from_environment() {
  const char* env = std::getenv("PENSCRIPT_MODEL");
  return env ? env : "";
}

class RnnEngine : public Engine {
 public:
  RnnEngine(const std::string& path, int threads, size_t piece_chars)
      : path_(path),
        base_(load(path)),
        sampler_(base_, path),
        resampling_(model_resampling(base_)),
        threads_(std::max(1, threads)),
        piece_chars_(piece_chars) {}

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

    // Blank lines need no network; the others, in pieces of whole words (line_pieces.h), are
    // one batch over the threads. A piece's random stream is set by its line and its place in
    // it.
    std::vector<std::string> texts;
    std::vector<size_t> ids, line_of;
    for (size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].find_first_not_of(' ') == std::string::npos) continue;
      const std::vector<std::string> pieces = split_into_pieces(lines[i], piece_chars_);
      for (size_t k = 0; k < pieces.size(); ++k) {
        texts.push_back(pieces[k]);
        ids.push_back(i + k * kPieceStreamStride);  // the first piece: the line's own stream
        line_of.push_back(i);
      }
    }
    std::vector<std::vector<ink::Ink>> pieces(lines.size());
    if (!texts.empty()) {
      const auto sampled = sampler->sample(texts, so, priming, ids);
      for (size_t j = 0; j < texts.size(); ++j) {
        ink::Ink ink = offsets_to_ink(sampled[j].offsets, options.x_height_mm, texts[j],
                                      resampling_.points_per_second);
        place_on_baseline(ink, options.x_height_mm);
        pieces[line_of[j]].push_back(std::move(ink));
      }
    }

    // One gap for the whole document, from the words the network spaced itself.
    const double gap_mm = piece_gap(pieces, kPieceGapXHeights * options.x_height_mm);
    std::vector<ink::Ink> out;
    for (size_t i = 0; i < lines.size(); ++i) {
      if (pieces[i].size() == 1) {
        pieces[i][0].text = lines[i];
        out.push_back(std::move(pieces[i][0]));
      } else {
        out.push_back(join_pieces(pieces[i], gap_mm, options.x_height_mm, lines[i]));
      }
    }
    return out;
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
                                        size_t piece_chars) {
  return std::make_unique<RnnEngine>(model_path, threads, piece_chars);
}

}  // namespace synth::rnn
