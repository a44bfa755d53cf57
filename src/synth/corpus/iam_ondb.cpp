// IAM-OnDB line-stroke XML and the normalisation of real handwriting to the corpus's frame.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "corpus.h"
#include "synth/corpus/percentile.h"
#include "synth/font/text_util.h"

namespace synth::corpus {
namespace {

using synth::font::attribute;

// The text of the element that starts at `pos`, up to its closing '>' (outside quotes).
std::string element_at(const std::string& text, size_t pos, const std::string& name) {
  const size_t end = synth::font::element_end(text, pos);
  if (end == std::string::npos) {
    throw CorpusError(name + ": an element at offset " + std::to_string(pos) + " never closes");
  }
  return text.substr(pos, end - pos + 1);
}

double number_attr(const std::string& el, const std::string& key, const std::string& where,
                   bool required) {
  std::string v;
  if (!attribute(el, key, v)) {
    if (required) throw CorpusError(where + ": missing " + key + "=");
    return 0;
  }
  const char* s = v.c_str();
  char* end = nullptr;
  double d = std::strtod(s, &end);
  if (end == s || *end || !std::isfinite(d))
    throw CorpusError(where + ": " + key + "=\"" + v + "\" is not a number");
  return d;
}

// Is the tag at `pos` exactly `<name` followed by a space, '>' or '/'?
bool tag_is(const std::string& text, size_t pos, const std::string& name) {
  size_t after = pos + 1 + name.size();
  return text.compare(pos + 1, name.size(), name) == 0 && after < text.size() &&
         (std::isspace(static_cast<unsigned char>(text[after])) || text[after] == '>' ||
          text[after] == '/');
}

constexpr double kCoreSpreadInXHeights = 0.95;

}  // namespace

ink::Ink parse_iam_ondb_xml(const std::string& xml, const std::string& name) {
  size_t set = xml.find("<StrokeSet");
  if (set == std::string::npos)
    throw CorpusError(name + ": no <StrokeSet> (not an IAM-OnDB stroke file)");
  size_t set_end = xml.find("</StrokeSet>", set);
  if (set_end == std::string::npos) throw CorpusError(name + ": <StrokeSet> is not closed");
  ink::Ink ink;
  bool have_t0 = false;
  double t0 = 0;
  size_t pos = set + 1;
  ink::Stroke* cur = nullptr;
  while ((pos = xml.find('<', pos)) != std::string::npos && pos < set_end) {
    if (tag_is(xml, pos, "Stroke")) {
      ink.strokes.emplace_back();
      cur = &ink.strokes.back();
    } else if (tag_is(xml, pos, "Point")) {
      std::string el = element_at(xml, pos, name);
      const std::string where = name + ": stroke " + std::to_string(ink.strokes.size()) +
                                " point " + std::to_string(cur ? cur->size() + 1 : 0);
      if (!cur) throw CorpusError(where + ": a <Point> outside any <Stroke>");
      ink::Point p;
      p.x = number_attr(el, "x", where, true);
      p.y = number_attr(el, "y", where, true);
      double t = number_attr(el, "time", where, false);
      if (!have_t0) {
        t0 = t;
        have_t0 = true;
      }
      p.t = t - t0;
      cur->push_back(p);
    } else if (xml.compare(pos, 9, "</Stroke>") == 0) {
      cur = nullptr;
    }
    ++pos;
  }
  ink.strokes.erase(
      std::remove_if(ink.strokes.begin(), ink.strokes.end(), [](auto& s) { return s.empty(); }),
      ink.strokes.end());
  if (ink.strokes.empty()) throw CorpusError(name + ": the <StrokeSet> has no points");
  return ink;
}

ink::Ink read_iam_ondb_xml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CorpusError(path + ": cannot read");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_iam_ondb_xml(buf.str(), path);
}

void normalize_line(ink::Ink& ink, double x_height_mm) {
  std::vector<double> ys;
  double min_x = 1e300;
  for (const auto& s : ink.strokes) {
    for (const auto& p : s) {
      ys.push_back(p.y);
      min_x = std::min(min_x, p.x);
    }
  }
  if (ys.size() < 2) return;
  // Most ink lies in the core band between baseline and x-height; ascenders and descenders are
  // the few points outside it. The spread between the 20th and 85th percentiles of y is 0.95
  // x-heights on the training corpus (median over 2000 held-out lines of `penscript corpus
  // --lines 40000 --seed 1`, deciles 0.75-1.27; the 85th percentile lies 0.03 x-heights from the
  // baseline), so a line scaled by it is the size the network was trained on. (It was 1.15, a
  // guess, which made primed and adapted lines 1.2x too large; docs/training.md.)
  double base = percentile(ys, 0.85);
  double top = percentile(ys, 0.20);
  double core = (base - top) / kCoreSpreadInXHeights;
  double k = core > 1e-9 ? x_height_mm / core : 1.0;
  for (auto& s : ink.strokes) {
    for (auto& p : s) {
      p.x = (p.x - min_x) * k;
      p.y = (p.y - base) * k;
    }
  }
}

}  // namespace synth::corpus
