#include "svg_font.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "svg/flatten.h"
#include "svg/path_sink.h"
#include "svg/svg_path.h"
#include "svg/xml_tree.h"
#include "text_util.h"

namespace synth::font {
namespace {

double dist(svg::Vec2 a, svg::Vec2 b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}
svg::Vec2 lerp(svg::Vec2 a, svg::Vec2 b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

// Path data into strokes in font units, each point as written: a glyph's dot is a stroke from a
// point to itself, so nothing is merged. Curves are cut into pieces about 10 font units long (a
// font is ~1000 units per em), 2 to 32 per curve, which is finer than the pen at any x-height.
class GlyphStrokes : public svg::PathSink {
 public:
  void move_to(svg::Vec2 p) override {
    strokes_.push_back({{p.x, p.y}});
    current_ = start_ = p;
  }
  void line_to(svg::Vec2 p) override {
    add(p);
    current_ = p;
  }
  void quad_to(svg::Vec2 q, svg::Vec2 end) override {
    // The cubic with the same curve as the quadratic.
    cubic_to(lerp(current_, q, 2.0 / 3.0), lerp(end, q, 2.0 / 3.0), end);
  }
  void cubic_to(svg::Vec2 c1, svg::Vec2 c2, svg::Vec2 end) override {
    const double len = dist(current_, c1) + dist(c1, c2) + dist(c2, end);
    // Clamped as a double: a huge (still finite) curve must not overflow the int conversion.
    const int pieces = static_cast<int>(std::max(2.0, std::min(32.0, std::ceil(len / 10.0))));
    std::vector<svg::Vec2> points;
    svg::flatten_cubic_in_pieces(current_, c1, c2, end, pieces, points);
    for (const svg::Vec2& p : points) add(p);
    current_ = end;
  }
  void arc_to(double, double, double, bool, bool, svg::Vec2) override {
    throw FontError("path: arcs (A) are not read in a stroke font");
  }
  void close() override {
    add(start_);
    current_ = start_;
  }

  // A lone move draws nothing; dropped, so every stroke has a length.
  std::vector<Polyline> take_strokes() {
    std::vector<Polyline> kept;
    for (Polyline& p : strokes_) {
      if (p.size() >= 2) kept.push_back(std::move(p));
    }
    return kept;
  }

 private:
  // The parser starts every path with a move, so there is always a stroke to add to.
  void add(svg::Vec2 p) { strokes_.back().push_back({p.x, p.y}); }

  std::vector<Polyline> strokes_;
  svg::Vec2 current_, start_;
};

// Every element called `name`, in document order.
void collect(const svg::XmlElement& e, const std::string& name,
             std::vector<const svg::XmlElement*>& out) {
  if (e.name == name) out.push_back(&e);
  for (const auto& child : e.children) collect(*child, name, out);
}

}  // namespace

std::vector<Polyline> parse_path(const std::string& d) {
  GlyphStrokes strokes;
  try {
    svg::parse_path_data(d, strokes);
  } catch (const svg::PathDataError& e) {
    throw FontError(std::string("path: ") + e.what());
  }
  return strokes.take_strokes();
}

Font parse_svg_font(const std::string& svg_text, const std::string& file) {
  std::unique_ptr<svg::XmlElement> root;
  try {
    root = svg::parse_xml(svg_text);
  } catch (const svg::XmlError& e) {
    throw FontError(file + (e.line > 0 ? ":" + std::to_string(e.line) : "") + ": " + e.what());
  }
  Font font;
  font.file = file;
  font.name = file_stem(file);
  std::vector<const svg::XmlElement*> fonts, glyphs;
  collect(*root, "font", fonts);
  if (fonts.empty()) throw FontError(file + ": not an SVG font (no <font> element)");
  double default_adv = 0;
  if (const std::string* adv = fonts.front()->attribute("horiz-adv-x"))
    default_adv = parse_number(*adv, file + ": <font> horiz-adv-x");
  collect(*root, "glyph", glyphs);
  int index = 0;
  for (const svg::XmlElement* element : glyphs) {
    ++index;
    const std::string* unicode = element->attribute("unicode");
    if (!unicode) continue;                        // a glyph only reachable by name
    std::u32string chars = utf8_decode(*unicode);  // the XML parser has decoded its entities
    if (chars.size() != 1) continue;               // ligatures are not used
    const std::string where =
        file + ": glyph " + std::to_string(index) + " '" + display_char(chars[0]) + "'";
    Glyph g;
    const std::string* adv = element->attribute("horiz-adv-x");
    g.advance = adv ? parse_number(*adv, where + " horiz-adv-x") : default_adv;
    if (g.advance < 0 || g.advance > 1e5) throw FontError(where + ": horiz-adv-x out of range");
    if (const std::string* d = element->attribute("d")) {
      try {
        g.strokes = parse_path(*d);
      } catch (const FontError& e) {
        throw FontError(where + ": " + e.what());
      }
    }
    for (Polyline& p : g.strokes) {
      for (Vec2& v : p) v.y = -v.y;  // SVG fonts are y up; ink is y down
    }
    g.left = 0;
    font.glyphs[chars[0]] = std::move(g);
  }
  if (font.glyphs.empty()) throw FontError(file + ": the font has no glyphs");
  return font;
}

Font load_svg_font(const std::string& path) {
  return parse_svg_font(read_text_file(path), path);
}

}  // namespace synth::font
