// IAM-OnDB line-stroke XML.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "corpus.h"
#include "svg/xml_tree.h"

namespace synth::corpus {
namespace {

double number_attr(const svg::XmlElement& el, const std::string& key, const std::string& where,
                   bool required) {
  const std::string* v = el.attribute(key);
  if (!v) {
    if (required) throw CorpusError(where + ": missing " + key + "=");
    return 0;
  }
  const char* s = v->c_str();
  char* end = nullptr;
  double d = std::strtod(s, &end);
  if (end == s || *end || !std::isfinite(d))
    throw CorpusError(where + ": " + key + "=\"" + *v + "\" is not a number");
  return d;
}

// The first <StrokeSet> in document order (the root itself in a bare stroke file).
const svg::XmlElement* find_stroke_set(const svg::XmlElement& el) {
  if (el.name == "StrokeSet") return &el;
  for (const auto& child : el.children)
    if (const svg::XmlElement* found = find_stroke_set(*child)) return found;
  return nullptr;
}

// Every <TextLine> in the document, in order: a line file has at most one, a whole form several.
void find_text_lines(const svg::XmlElement& el, std::vector<const svg::XmlElement*>& out) {
  if (el.name == "TextLine") out.push_back(&el);
  for (const auto& child : el.children) find_text_lines(*child, out);
}

}  // namespace

ink::Ink parse_iam_ondb_xml(const std::string& xml, const std::string& name) {
  std::unique_ptr<svg::XmlElement> root;
  try {
    // Expat with the SVG reader's limits: the samples import reads this from uploads.
    root = svg::parse_xml(xml);
  } catch (const svg::XmlError& e) {
    throw CorpusError(name + ": " + e.what());  // "line N: ..." when Expat knows the line
  }
  const svg::XmlElement* set = find_stroke_set(*root);
  if (!set) throw CorpusError(name + ": no <StrokeSet> (not an IAM-OnDB stroke file)");
  ink::Ink ink;
  bool have_t0 = false;
  double t0 = 0;
  for (const auto& stroke : set->children) {
    if (stroke->name == "Point") {
      throw CorpusError(name + ": line " + std::to_string(stroke->line) +
                        ": a <Point> outside any <Stroke>");
    }
    if (stroke->name != "Stroke") continue;
    ink::Stroke& cur = ink.strokes.emplace_back();
    for (const auto& point : stroke->children) {
      if (point->name != "Point") continue;
      const std::string where = name + ": stroke " + std::to_string(ink.strokes.size()) +
                                " point " + std::to_string(cur.size() + 1);
      ink::Point p;
      p.x = number_attr(*point, "x", where, true);
      p.y = number_attr(*point, "y", where, true);
      double t = number_attr(*point, "time", where, false);
      if (!have_t0) {
        t0 = t;
        have_t0 = true;
      }
      p.t = t - t0;
      cur.push_back(p);
    }
  }
  ink.strokes.erase(
      std::remove_if(ink.strokes.begin(), ink.strokes.end(), [](auto& s) { return s.empty(); }),
      ink.strokes.end());
  if (ink.strokes.empty()) throw CorpusError(name + ": the <StrokeSet> has no points");
  std::vector<const svg::XmlElement*> text_lines;
  find_text_lines(*root, text_lines);
  if (text_lines.size() > 1) {
    throw CorpusError(name + ": the file holds " + std::to_string(text_lines.size()) +
                      " lines of a form; read IAM-OnDB's line-stroke files, one line each");
  }
  if (!text_lines.empty()) {
    if (const std::string* text = text_lines.front()->attribute("text")) ink.text = *text;
  }
  return ink;
}

ink::Ink read_iam_ondb_xml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CorpusError(path + ": cannot read");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_iam_ondb_xml(buf.str(), path);
}

}  // namespace synth::corpus
