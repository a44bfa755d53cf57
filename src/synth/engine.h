// A handwriting engine turns lines of text into ink. The layout (src/text) asks an engine for
// lines; it never cares which engine it is: the stroke-font engine (synth/font), the network
// (synth/rnn) or ink read from files.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "synth/cancel.h"
#include "synth/default_bias.h"

namespace synth {

// Text the engine cannot write. `characters` holds each offending character once, in order.
struct UnsupportedText : std::invalid_argument {
  UnsupportedText(const std::string& message, std::string chars)
      : std::invalid_argument(message), characters(std::move(chars)) {}
  std::string characters;
};

// `path` with its modification time and size when it is a file; "" otherwise (missing, a folder).
inline std::string file_revision(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return "";
  const auto stamp = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
  const auto size = std::filesystem::file_size(path, ec);
  return path + "@" + std::to_string(stamp) + ":" + std::to_string(size);
}

struct Options {
  double x_height_mm = 2.5;    // height of a lowercase x; everything scales with it
  double bias = kDefaultBias;  // neatness: 0 = wild, larger = neater (Graves' sampling bias)
  double temperature = 1.0;    // rnn: scales the sampling noise after the bias (0 = the means)
  uint64_t seed = 1;           // same seed, same text, same options: same ink
  std::string style;  // engine-specific: a font or writer for `font`, a style file for `rnn`
  // rnn, a network with style inputs: "random" writes as a writer that never was, drawn from the
  // training writers' style vectors by writer_seed; a number ("12") as that training writer; ""
  // as the style's fitted writer, or the average writer. Ignored by the font engine.
  std::string writer;
  uint64_t writer_seed = 1;
  // Work that may be stopped before it ends (synth/cancel.h): write_lines then throws Cancelled.
  // Not part of the ink: a run that is not cancelled writes the same ink with or without it.
  const CancelToken* cancel = nullptr;
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;
  // The characters of `text` this engine cannot write, each once, in order of appearance.
  virtual std::string unsupported(const std::string& text) const = 0;
  // Lines of one document, by one writer: the writer's style stays the same across the lines, while
  // no two lines (or repeated letters) are identical. Each line: baseline at y = 0, starting at x =
  // 0, millimetres, y down. Throws UnsupportedText before doing any work if a line has a character
  // the engine cannot write; throws Cancelled when options.cancel says stop.
  virtual std::vector<ink::Ink> write_lines(const std::vector<std::string>& lines,
                                            const Options& options) = 0;
  // Changes whenever the files behind `style` change (a style post-trained again, a sample file
  // rewritten), so that a cache of this engine's ink (synth/caching_engine.h) writes again rather
  // than show old handwriting. The default: the modification time and size of `style` when it
  // names a file; "" otherwise.
  virtual std::string style_revision(const std::string& style) const {
    return file_revision(style);
  }
  ink::Ink write_line(const std::string& text, const Options& options) {
    return write_lines({text}, options).at(0);
  }
};

// The engines this build has ("font", "rnn", ...), and one by name (throws std::invalid_argument
// listing the available names).
std::vector<std::string> engine_names();
std::unique_ptr<Engine> make_engine(const std::string& name);
std::string default_engine_name();

}  // namespace synth
