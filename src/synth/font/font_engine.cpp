#include "font_engine.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "font_library.h"
#include "line_layout.h"
#include "motion.h"
#include "rng.h"
#include "text_util.h"

namespace synth::font {

const char* default_font_name() {
  return "HersheyScripts";
}

StyleChoice parse_style(const std::string& style) {
  StyleChoice c;
  size_t start = 0;
  while (start <= style.size()) {
    size_t comma = style.find(',', start);
    std::string tok =
        style.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!tok.empty() && std::isspace(static_cast<unsigned char>(tok.front()))) tok.erase(0, 1);
    while (!tok.empty() && std::isspace(static_cast<unsigned char>(tok.back()))) tok.pop_back();
    if (tok.rfind("writer=", 0) == 0) {
      std::string num = tok.substr(7);
      char* end = nullptr;
      long long v = std::strtoll(num.c_str(), &end, 10);
      if (num.empty() || *end)
        throw std::invalid_argument("style: writer must be a number: '" + tok + "'");
      c.has_writer = true;
      c.writer = v;
    } else if (tok == "random") {
      c.random_font = true;
    } else if (tok == "plain") {
      c.plain = true;
    } else if (!tok.empty()) {
      if (!c.font.empty()) throw std::invalid_argument("style: two fonts given: '" + style + "'");
      c.font = tok;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return c;
}

std::string FontEngine::unsupported(const std::string& text) const {
  std::string bad;
  std::u32string seen;
  for (char32_t c : utf8_decode(text)) {
    bool printable = c >= 0x20 && c <= 0x7E;
    if (printable && (fallback_glyph(c) || c == ' ')) continue;
    if (seen.find(c) != std::u32string::npos) continue;
    seen.push_back(c);
    bad += utf8_encode(c);
  }
  return bad;
}

void FontEngine::check_supported(const std::vector<std::string>& lines) const {
  std::string bad;
  for (const std::string& line : lines) {
    for (char32_t c : utf8_decode(unsupported(line))) {
      if (utf8_decode(bad).find(c) == std::u32string::npos) bad += utf8_encode(c);
    }
  }
  if (bad.empty()) return;
  std::string names;
  for (char32_t c : utf8_decode(bad)) {
    if (!names.empty()) names += ", ";
    std::string shown =
        c >= 0x20 && c <= 0x7E ? std::string(1, static_cast<char>(c)) : utf8_encode(c);
    names += (c == '\t')               ? "tab (U+0009)"
             : (c < 0x20 || c == 0x7F) ? display_char(c)
                                       : "'" + shown + "' (" + display_char(c) + ")";
  }
  throw UnsupportedText("the font engine cannot write: " + names +
                            " (it writes printable ASCII: letters, digits, punctuation and spaces)",
                        bad);
}

WriterStyle FontEngine::writer_for(const Options& options) const {
  StyleChoice c = parse_style(options.style);
  std::shared_ptr<const Font> font;
  if (!c.font.empty()) {
    font = find_font(c.font);
  } else if (!c.random_font && !c.has_writer) {
    font = find_font(default_font_name());
  }
  int64_t id = c.has_writer ? c.writer : static_cast<int64_t>(options.seed & 0x7FFFFFFFFFFFull);
  WriterStyle w = make_writer(id, shipped_fonts(), font);
  if (c.plain) {
    WriterStyle neutral;
    neutral.id = w.id;
    neutral.font = w.font;
    w = neutral;
  }
  return w;
}

std::vector<ink::Ink> FontEngine::write_lines_as(const WriterStyle& writer,
                                                 const std::vector<std::string>& lines,
                                                 const Options& options,
                                                 uint64_t first_line) const {
  check_supported(lines);
  if (!(options.x_height_mm > 0) || options.x_height_mm > 1000) {
    throw std::invalid_argument("font engine: x_height_mm must be in (0, 1000]");
  }
  LayoutOptions lo;
  lo.x_height_mm = options.x_height_mm;
  lo.variation = variation_from_bias(options.bias);
  MotionOptions mo;
  mo.sample_rate_hz = sample_rate_hz_;
  mo.x_height_mm = options.x_height_mm * writer.size;
  mo.speed = writer.speed;
  std::vector<ink::Ink> out;
  out.reserve(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    stop_if_cancelled(options.cancel);  // one look per line, the unit of this engine's work
    Rng rng(mix_seed({options.seed, static_cast<uint64_t>(writer.id), first_line + i}));
    ink::Ink ink = add_motion(layout_line(lines[i], writer, lo, rng), mo);
    // Rounding the corners can pull the first ink off x = 0; every line starts there.
    ink::Box box = ink::bounds(ink);
    if (!box.empty) ink::translate(ink, -box.min_x, 0);
    ink.text = lines[i];
    out.push_back(std::move(ink));
  }
  return out;
}

std::vector<ink::Ink> FontEngine::write_lines(const std::vector<std::string>& lines,
                                              const Options& options) {
  check_supported(lines);
  return write_lines_as(writer_for(options), lines, options);
}

std::unique_ptr<synth::Engine> make_font_engine() {
  return std::make_unique<FontEngine>();
}

}  // namespace synth::font
