#include "layout.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace text {

namespace {

// Typical proportions of handwriting to its x-height: where ascenders reach and descenders end.
constexpr double kAscent = 2.0, kDescent = 1.2, kDefaultPitch = 3.2;

size_t utf8_length(unsigned char lead) {
  if (lead >= 0xF0) return 4;
  if (lead >= 0xE0) return 3;
  if (lead >= 0xC0) return 2;
  return 1;
}

std::vector<std::string> code_points(const std::string& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size();) {
    const size_t n = std::min(utf8_length(static_cast<unsigned char>(s[i])), s.size() - i);
    out.push_back(s.substr(i, n));
    i += n;
  }
  return out;
}

// Writes `lines` in one engine call (one writer, one document) and checks the engine kept count.
std::vector<ink::Ink> write_all(synth::Engine& engine, const std::vector<std::string>& lines,
                                const synth::Options& options) {
  if (lines.empty()) return {};
  std::vector<ink::Ink> out = engine.write_lines(lines, options);
  if (out.size() != lines.size()) {
    throw std::runtime_error("engine '" + engine.name() + "' returned " +
                             std::to_string(out.size()) + " lines for " +
                             std::to_string(lines.size()));
  }
  return out;
}

// A non-blank source line in words, for the width wrap.
struct HardLine {
  double indent_mm = 0;
  std::vector<std::string> words;
  std::vector<size_t> gaps;  // spaces before each word (the first's is the indent)
};

// A line to write: its text, where it starts, and which hard line it came from (-1: blank line).
struct Planned {
  std::string text;
  double indent_mm = 0;
  double estimate_mm = 0;
  int hard = -1;
};

class WidthWrap {
 public:
  WidthWrap(synth::Engine& engine, const synth::Options& options, double width_mm)
      : engine_(engine), options_(options), width_(width_mm) {}

  double space_mm() const { return space_; }

  void measure_space() {
    // A space is what "a a" has over "aa"; engines differ, so it is measured, within sane bounds.
    const double xh = options_.x_height_mm;
    space_ = 0.6 * xh;
    if (engine_.unsupported("a a").empty()) {
      std::vector<ink::Ink> ink = write_all(engine_, {"a a", "aa"}, options_);
      const double s = ink_extent(ink[0]) - ink_extent(ink[1]);
      if (std::isfinite(s)) space_ = std::clamp(s, 0.3 * xh, 2.0 * xh);
    }
  }

  // Measures every distinct word once; cuts words wider than the line with hyphens.
  void measure_words(std::vector<HardLine>& hard) {
    std::vector<std::string> unknown;
    for (const HardLine& h : hard) {
      for (const std::string& w : h.words) {
        if (widths_.emplace(w, -1.0).second) unknown.push_back(w);
      }
    }
    measure(unknown);
    for (HardLine& h : hard) {
      std::vector<std::string> words;
      std::vector<size_t> gaps;
      for (size_t i = 0; i < h.words.size(); ++i) {
        const double room = i == 0 ? width_ - h.indent_mm : width_;
        std::vector<std::string> pieces = fit(h.words[i], room);
        for (size_t k = 0; k < pieces.size(); ++k) {
          words.push_back(pieces[k]);
          gaps.push_back(k == 0 ? h.gaps[i] : 1);
        }
      }
      h.words = std::move(words);
      h.gaps = std::move(gaps);
    }
  }

  double width_of(const std::string& word) const { return widths_.at(word); }
  void inflate(const std::string& word, double factor) { widths_.at(word) *= factor; }

 private:
  void measure(const std::vector<std::string>& words) {
    std::vector<ink::Ink> ink = write_all(engine_, words, options_);
    for (size_t i = 0; i < words.size(); ++i) widths_[words[i]] = ink_extent(ink[i]);
  }

  // The word, or hyphenated pieces of it that each fit in `room` by measurement.
  std::vector<std::string> fit(const std::string& word, double room) {
    const double w = widths_.at(word);
    const size_t n = char_count(word);
    if (w <= room || n <= 2) return {word};
    size_t max_chars = std::max<size_t>(2, static_cast<size_t>(n * room / w));
    for (int attempt = 0; attempt < 6; ++attempt) {
      std::vector<std::string> pieces = hyphenate(word, max_chars);
      std::vector<std::string> unknown;
      for (const std::string& p : pieces) {
        if (widths_.emplace(p, -1.0).second) unknown.push_back(p);
      }
      measure(unknown);
      double widest = 0;
      for (const std::string& p : pieces) widest = std::max(widest, widths_.at(p));
      if (widest <= room || max_chars == 2) return pieces;
      max_chars = std::max<size_t>(2, static_cast<size_t>(max_chars * room / widest));
    }
    return hyphenate(word, 2);
  }

  synth::Engine& engine_;
  const synth::Options& options_;
  double width_;
  double space_ = 0;
  std::unordered_map<std::string, double> widths_;
};

// Greedy fill of one hard line with the estimated widths, up to the width.
void plan_hard_line(const HardLine& h, int index, double width, double space, const WidthWrap& wrap,
                    std::vector<Planned>& out) {
  const double target = width;
  Planned cur;
  bool empty = true;
  for (size_t i = 0; i < h.words.size(); ++i) {
    const double w = wrap.width_of(h.words[i]);
    if (!empty) {
      const double with = cur.estimate_mm + h.gaps[i] * space + w;
      if (cur.indent_mm + with <= target) {
        cur.text.append(h.gaps[i], ' ');
        cur.text += h.words[i];
        cur.estimate_mm = with;
        continue;
      }
      out.push_back(cur);
    }
    cur = Planned{h.words[i], i == 0 ? h.indent_mm : 0.0, w, index};
    empty = false;
  }
  if (!empty) out.push_back(cur);
}

}  // namespace

double line_pitch_mm(const PageOptions& page, double x_height_mm) {
  return page.line_spacing_mm > 0 ? page.line_spacing_mm : kDefaultPitch * x_height_mm;
}

double ink_extent(const ink::Ink& line) {
  ink::Box b = ink::bounds(line);
  return b.empty ? 0 : std::max(0.0, b.max_x);
}

void check_supported(const std::vector<SourceLine>& source, const synth::Engine& engine) {
  std::vector<std::string> bad;
  std::ostringstream where;
  for (const SourceLine& line : source) {
    const std::string missing = engine.unsupported(line.text);
    if (missing.empty()) continue;
    for (const std::string& c : code_points(missing)) {
      if (std::find(bad.begin(), bad.end(), c) != bad.end()) continue;
      bad.push_back(c);
      if (bad.size() > 12) continue;  // enough to act on; the count says the rest
      const size_t byte = line.text.find(c);
      const size_t column =
          byte == std::string::npos ? 0 : char_count(line.text.substr(0, byte)) + 1;
      where << (bad.size() > 1 ? ", " : "") << "'" << c << "' (line " << line.number << ", column "
            << column << ")";
    }
  }
  if (bad.empty()) return;
  std::ostringstream msg;
  msg << "the '" << engine.name() << "' engine cannot write " << bad.size() << " character"
      << (bad.size() > 1 ? "s" : "") << ": " << where.str();
  if (bad.size() > 12) msg << " and " << bad.size() - 12 << " more";
  throw TextError(msg.str());
}

Layout lay_out(const std::string& input, synth::Engine& engine, const synth::Options& options,
               const LayoutOptions& layout) {
  const std::vector<SourceLine> source = split_source(input);
  check_supported(source, engine);
  const PageOptions& page = layout.page;
  const double xh = options.x_height_mm;
  if (!(xh > 0)) throw TextError("the handwriting size must be positive");
  const double width = page.width_mm - page.margin_left_mm - page.margin_right_mm;
  if (!(width >= 3 * xh)) {
    throw TextError("the page is too narrow: " + std::to_string(width) +
                    " mm between the margins for " + std::to_string(xh) + " mm letters");
  }
  WidthWrap wrap(engine, options, width);
  wrap.measure_space();
  Layout result;
  result.space_mm = wrap.space_mm();

  std::vector<Planned> planned;
  std::vector<ink::Ink> inks;
  auto write_planned = [&] {
    std::vector<std::string> texts;
    for (const Planned& p : planned) {
      if (p.hard >= 0) texts.push_back(p.text);
    }
    std::vector<ink::Ink> written = write_all(engine, texts, options);
    inks.assign(planned.size(), ink::Ink{});
    for (size_t i = 0, k = 0; i < planned.size(); ++i) {
      if (planned[i].hard >= 0) inks[i] = std::move(written[k++]);
    }
    ++result.rounds;
  };

  if (layout.chars_per_line > 0) {
    for (const std::string& line : wrap_by_characters(source, layout.chars_per_line)) {
      const size_t lead = std::min(line.find_first_not_of(' '), line.size());
      Planned p{line.substr(lead), lead * wrap.space_mm(), 0, line.empty() ? -1 : 0};
      planned.push_back(p);
    }
    write_planned();
  } else {
    std::vector<HardLine> hard;
    std::vector<int> order;  // per source line: its hard line, or -1 for a blank line
    for (const SourceLine& line : source) {
      if (line.blank()) {
        order.push_back(-1);
        continue;
      }
      HardLine h;
      for (const Word& w : split_words(line.text)) {
        h.words.push_back(w.text);
        h.gaps.push_back(w.leading_spaces);
      }
      h.indent_mm = std::min(h.gaps[0] * wrap.space_mm(), width / 2);
      order.push_back(static_cast<int>(hard.size()));
      hard.push_back(std::move(h));
    }
    wrap.measure_words(hard);
    for (int round = 0; round < std::max(1, layout.max_rounds); ++round) {
      planned.clear();
      for (int h : order) {
        if (h < 0) {
          planned.push_back(Planned{});
        } else {
          plan_hard_line(hard[h], h, width, wrap.space_mm(), wrap, planned);
        }
      }
      write_planned();
      bool over = false;
      for (size_t i = 0; i < planned.size(); ++i) {
        const Planned& p = planned[i];
        const double actual = p.indent_mm + ink_extent(inks[i]);
        if (p.hard < 0 || actual <= width) continue;
        // The line came out wider than its words measured alone (joins, a hand that spreads):
        // its words count wider from now on, so only this line's neighbourhood re-breaks.
        const double estimate = p.indent_mm + p.estimate_mm;
        const bool several_words = p.text.find(' ') != std::string::npos;
        if (several_words) {
          for (const Word& w : split_words(p.text)) wrap.inflate(w.text, 1.005 * actual / estimate);
          over = true;
        }
      }
      if (!over) break;
    }
  }

  // Lines still past the margin (width wrap only; the paper's rule keeps what it was asked for).
  for (size_t i = 0; i < planned.size(); ++i) {
    const Planned& p = planned[i];
    const double actual = p.indent_mm + ink_extent(inks[i]);
    if (p.hard < 0 || actual <= width || layout.chars_per_line > 0) continue;
    ink::scale(inks[i], (width - p.indent_mm) / ink_extent(inks[i]));
    ++result.shrunk_lines;
  }

  // Lines onto pages.
  const double pitch = line_pitch_mm(page, xh);
  const double first = page.margin_top_mm + kAscent * xh;
  const double last = page.height_mm - page.margin_bottom_mm - kDescent * xh;
  if (first > last) throw TextError("the page is too short for one line between its margins");
  double y = first;
  PageInk current;
  auto new_page = [&] {
    result.pages.push_back(std::move(current));
    current = PageInk{};
    y = first;
  };
  for (size_t i = 0; i < planned.size(); ++i) {
    const Planned& p = planned[i];
    if (p.hard < 0) {
      if (!current.lines.empty()) y += pitch;  // a blank line, unless at the top of a page
      continue;
    }
    if (y > last + 1e-9) new_page();
    ink::Ink line = std::move(inks[i]);
    const double extent = ink_extent(line);
    double x = page.margin_left_mm + p.indent_mm;
    if (page.align == Align::kCenter) x = page.margin_left_mm + (width - extent) / 2;
    if (page.align == Align::kRight) x = page.margin_left_mm + width - extent;
    ink::translate(line, x, y);
    for (ink::Stroke& s : line.strokes) current.ink.strokes.push_back(std::move(s));
    current.lines.push_back(p.text);
    ++result.lines;
    y += pitch;
  }
  if (!current.lines.empty()) result.pages.push_back(std::move(current));
  for (PageInk& pg : result.pages) {
    for (size_t i = 0; i < pg.lines.size(); ++i) pg.ink.text += (i ? "\n" : "") + pg.lines[i];
  }
  return result;
}

}  // namespace text
