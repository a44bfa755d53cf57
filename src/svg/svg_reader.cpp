#include "svg_reader.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "affine.h"
#include "curve_builder.h"
#include "svg_numbers.h"
#include "svg_path.h"
#include "svg_style.h"
#include "svg_units.h"
#include "xml_tree.h"

namespace svg {

namespace {

constexpr int kMaxUseDepth = 16;

// Elements whose content is never drawn where it stands (definitions, resources, metadata).
const std::set<std::string> kNotDrawn = {"defs",
                                         "symbol",
                                         "clipPath",
                                         "mask",
                                         "marker",
                                         "pattern",
                                         "linearGradient",
                                         "radialGradient",
                                         "filter",
                                         "title",
                                         "desc",
                                         "metadata",
                                         "style",
                                         "script",
                                         "font",
                                         "font-face",
                                         "foreignObject",
                                         "namedview",
                                         "view",
                                         "cursor",
                                         "animate",
                                         "set",
                                         "animateTransform",
                                         "animateMotion"};

const std::set<std::string> kShapes = {"path", "rect",     "circle", "ellipse",
                                       "line", "polyline", "polygon"};

class Reader {
 public:
  Reader(const SvgReadOptions& options)
      : options_(options), builder_(options.tolerance_mm, options.max_points) {}

  SvgReading read(const std::string& text) {
    XmlLimits limits;
    limits.max_bytes = options_.max_bytes;
    limits.max_elements = options_.max_elements;
    std::unique_ptr<XmlElement> root;
    try {
      root = parse_xml(text, limits);
    } catch (const XmlError& e) {
      throw SvgError(std::string("not a readable SVG: ") + e.what(), e.line);
    }
    if (root->name != "svg")
      throw SvgError("the root element is <" + root->name + ">, not <svg>", root->line);
    index(*root);
    const Affine to_mm = root_transform(*root);
    Style style;
    style = compute_style(*root, style, sheet_);
    try {
      if (style.display) children(*root, to_mm, style, 0);
    } catch (const std::length_error& e) {
      throw SvgError(std::string("the drawing is too large: ") + e.what() + " after flattening",
                     line_);
    } catch (const std::range_error& e) {
      throw SvgError("line " + std::to_string(line_) + ": " + e.what(), line_);
    }
    notes();
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(const XmlElement& e, const std::string& what) {
    std::string where = "line " + std::to_string(e.line) + ": <" + e.name;
    if (const std::string* id = e.attribute("id")) where += " id=\"" + *id + "\"";
    throw SvgError(where + ">: " + what, e.line);
  }

  // Ids for <use>, and the style sheets, before drawing anything.
  void index(const XmlElement& e) {
    if (const std::string* id = e.attribute("id")) ids_.emplace(*id, &e);
    if (e.name == "style") sheet_.add(e.text);
    for (const auto& c : e.children) index(*c);
  }

  double length(const XmlElement& e, const char* name, double fallback, double percent_of) {
    const std::string* v = e.attribute(name);
    if (!v) return fallback;
    Length l;
    if (!parse_length(*v, l))
      fail(e, std::string(name) + "=\"" + v->substr(0, 30) + "\" is not a length");
    return to_px(l, percent_of);
  }

  // Maps the root's user units onto millimetres, and records the page size.
  Affine root_transform(const XmlElement& svg) {
    auto size_mm = [&](const char* name, double& mm) {
      const std::string* v = svg.attribute(name);
      if (!v) return false;
      Length l;
      if (!parse_length(*v, l))
        fail(svg, std::string(name) + "=\"" + v->substr(0, 30) + "\" is not a length");
      if (l.unit == "%") return false;  // relative to a window we do not have
      to_mm(l, mm);
      if (!(mm > 0)) fail(svg, std::string(name) + " must be positive");
      return true;
    };
    double w = 0, h = 0;
    const bool has_w = size_mm("width", w), has_h = size_mm("height", h);
    const std::string* vb_text = svg.attribute("viewBox");
    if (!vb_text) {
      // No viewBox: user units are CSS pixels.
      if (has_w) result_.width_mm = w;
      if (has_h) result_.height_mm = h;
      vb_ = {0, 0, has_w ? w / kMmPerPx : 0, has_h ? h / kMmPerPx : 0};
      return Affine::scale(kMmPerPx, kMmPerPx);
    }
    ViewBox vb;
    try {
      vb = parse_view_box(*vb_text);
    } catch (const ViewportError& e) {
      fail(svg, e.what());
    }
    vb_ = vb;
    if (!has_w && !has_h) {
      w = vb.width * kMmPerPx;
      h = vb.height * kMmPerPx;
    } else if (!has_w) {
      w = h * vb.width / vb.height;
    } else if (!has_h) {
      h = w * vb.height / vb.width;
    }
    result_.width_mm = w;
    result_.height_mm = h;
    const std::string* par = svg.attribute("preserveAspectRatio");
    try {
      return viewport_transform(vb, par ? *par : "", w, h);
    } catch (const ViewportError& e) {
      fail(svg, e.what());
    }
  }

  void children(const XmlElement& e, const Affine& ctm, const Style& style, int use_depth) {
    for (const auto& c : e.children) element(*c, ctm, style, use_depth);
  }

  void element(const XmlElement& e, Affine ctm, const Style& parent, int use_depth) {
    line_ = e.line;
    if (++visits_ > options_.max_visits) {
      fail(e, "the drawing has more than " + std::to_string(options_.max_visits) +
                  " elements to draw, counting those <use> repeats");
    }
    if (kNotDrawn.count(e.name)) return;
    if (e.name == "text") {
      ++result_.text_skipped;
      return;
    }
    if (e.name == "image") {
      ++result_.images_skipped;
      return;
    }
    const bool group =
        e.name == "g" || e.name == "a" || e.name == "switch" || e.name == "svg" || e.name == "use";
    if (!group && !kShapes.count(e.name)) return;  // editors' own elements, unknown elements
    const Style style = compute_style(e, parent, sheet_);
    if (!style.display || style.transparent) {
      if (kShapes.count(e.name)) ++result_.invisible_skipped;
      return;
    }
    if (const std::string* t = e.attribute("transform")) {
      try {
        ctm = ctm * parse_transform(*t);
      } catch (const TransformError& err) {
        fail(e, std::string("transform: ") + err.what());
      }
    }
    if (e.name == "svg") {
      nested_svg(e, ctm, style, use_depth);
    } else if (e.name == "use") {
      use(e, ctm, style, use_depth);
    } else if (group) {
      children(e, ctm, style, use_depth);
    } else {
      shape(e, ctm, style);
    }
  }

  void nested_svg(const XmlElement& e, Affine ctm, const Style& style, int use_depth) {
    const double x = length(e, "x", 0, vb_.width), y = length(e, "y", 0, vb_.height);
    ctm = ctm * Affine::translate(x, y);
    if (const std::string* vb_text = e.attribute("viewBox")) {
      try {
        const ViewBox vb = parse_view_box(*vb_text);
        const double w = length(e, "width", vb_.width, vb_.width),
                     h = length(e, "height", vb_.height, vb_.height);
        const std::string* par = e.attribute("preserveAspectRatio");
        ctm = ctm * viewport_transform(vb, par ? *par : "", w, h);
      } catch (const ViewportError& err) {
        fail(e, err.what());
      }
    }
    children(e, ctm, style, use_depth);
  }

  void use(const XmlElement& e, Affine ctm, const Style& style, int use_depth) {
    const std::string* href = e.attribute("href");
    if (!href) href = e.attribute("xlink:href");
    if (!href || href->empty() || (*href)[0] != '#') {
      ++unresolved_uses_;
      return;
    }
    const auto it = ids_.find(href->substr(1));
    if (it == ids_.end()) {
      ++unresolved_uses_;
      return;
    }
    if (use_depth >= kMaxUseDepth) fail(e, "<use> nested deeper than 16 (a reference loop?)");
    ctm = ctm * Affine::translate(length(e, "x", 0, vb_.width), length(e, "y", 0, vb_.height));
    const XmlElement& target = *it->second;
    if (target.name == "symbol") {
      const Style s = compute_style(target, style, sheet_);
      if (s.display) children(target, ctm, s, use_depth + 1);
    } else {
      element(target, ctm, style, use_depth + 1);
    }
  }

  void shape(const XmlElement& e, const Affine& ctm, const Style& style) {
    const bool open_shape = e.name == "line" || e.name == "polyline";
    if (!style.visible) {
      ++result_.invisible_skipped;
      return;
    }
    if (!style.stroked()) {
      if (style.fill && !open_shape) {
        ++result_.filled_skipped;
        if (!options_.outline_fills) return;
      } else {
        ++result_.invisible_skipped;
        return;
      }
    }
    builder_.set_transform(ctm);
    const size_t before = builder_.points();
    if (e.name == "path") {
      if (const std::string* d = e.attribute("d")) {
        try {
          parse_path_data(*d, builder_);
        } catch (const PathDataError& err) {
          fail(e, err.what());
        }
      }
    } else if (e.name == "line") {
      builder_.move_to({length(e, "x1", 0, vb_.width), length(e, "y1", 0, vb_.height)});
      builder_.line_to({length(e, "x2", 0, vb_.width), length(e, "y2", 0, vb_.height)});
    } else if (e.name == "polyline" || e.name == "polygon") {
      points(e);
    } else if (e.name == "rect") {
      rect(e);
    } else if (e.name == "circle") {
      const double r = length(e, "r", 0, diagonal());
      if (r < 0) fail(e, "r is negative");
      if (r > 0)
        builder_.ellipse({length(e, "cx", 0, vb_.width), length(e, "cy", 0, vb_.height)}, r, r);
    } else if (e.name == "ellipse") {
      const double rx = length(e, "rx", 0, vb_.width), ry = length(e, "ry", 0, vb_.height);
      if (rx < 0 || ry < 0) fail(e, "rx or ry is negative");
      if (rx > 0 && ry > 0)
        builder_.ellipse({length(e, "cx", 0, vb_.width), length(e, "cy", 0, vb_.height)}, rx, ry);
    }
    std::vector<ink::Stroke> strokes = builder_.take_strokes();
    if (builder_.points() > before && !strokes.empty()) ++result_.shapes_drawn;
    for (ink::Stroke& s : strokes) result_.ink.strokes.push_back(std::move(s));
  }

  double diagonal() const { return std::hypot(vb_.width, vb_.height) / std::sqrt(2.0); }

  void points(const XmlElement& e) {
    const std::string* text = e.attribute("points");
    if (!text) return;
    std::vector<double> v;
    if (!parse_number_list(*text, v)) fail(e, "points is not a list of numbers");
    if (v.size() % 2 != 0) fail(e, "points has an odd count of numbers");
    if (v.size() < 4) return;
    builder_.move_to({v[0], v[1]});
    for (size_t i = 2; i + 1 < v.size(); i += 2) builder_.line_to({v[i], v[i + 1]});
    if (e.name == "polygon") builder_.close();
  }

  void rect(const XmlElement& e) {
    const double x = length(e, "x", 0, vb_.width), y = length(e, "y", 0, vb_.height);
    const double w = length(e, "width", 0, vb_.width), h = length(e, "height", 0, vb_.height);
    if (w < 0 || h < 0) fail(e, "width or height is negative");
    if (w == 0 || h == 0) return;  // not rendered
    // A missing (or "auto") rx takes ry's value and the other way round; both are at most half.
    const std::string* rx_text = e.attribute("rx");
    const std::string* ry_text = e.attribute("ry");
    const bool has_rx = rx_text && *rx_text != "auto", has_ry = ry_text && *ry_text != "auto";
    double rx = has_rx ? length(e, "rx", 0, vb_.width) : 0;
    double ry = has_ry ? length(e, "ry", 0, vb_.height) : 0;
    if (rx < 0 || ry < 0) fail(e, "rx or ry is negative");
    if (!has_rx) rx = ry;
    if (!has_ry) ry = rx;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    if (rx <= 0 || ry <= 0) {
      builder_.move_to({x, y});
      builder_.line_to({x + w, y});
      builder_.line_to({x + w, y + h});
      builder_.line_to({x, y + h});
      builder_.close();
      return;
    }
    builder_.move_to({x + rx, y});
    builder_.line_to({x + w - rx, y});
    builder_.arc_to(rx, ry, 0, false, true, {x + w, y + ry});
    builder_.line_to({x + w, y + h - ry});
    builder_.arc_to(rx, ry, 0, false, true, {x + w - rx, y + h});
    builder_.line_to({x + rx, y + h});
    builder_.arc_to(rx, ry, 0, false, true, {x, y + h - ry});
    builder_.line_to({x, y + ry});
    builder_.arc_to(rx, ry, 0, false, true, {x + rx, y});
    builder_.close();
  }

  void notes() {
    auto& n = result_.notes;
    if (result_.filled_skipped) {
      n.push_back(std::to_string(result_.filled_skipped) +
                  (options_.outline_fills
                       ? " filled shapes without a stroke drawn as outlines"
                       : " filled shapes without a stroke were not drawn (a pen draws "
                         "lines; give them a stroke, or ask for outlines)"));
    }
    if (result_.text_skipped) {
      n.push_back(std::to_string(result_.text_skipped) +
                  " <text> elements were not drawn (convert text to paths in the editor)");
    }
    if (result_.images_skipped)
      n.push_back(std::to_string(result_.images_skipped) + " images were not drawn");
    if (result_.invisible_skipped) {
      n.push_back(std::to_string(result_.invisible_skipped) +
                  " hidden or unstroked shapes were not drawn");
    }
    if (unresolved_uses_)
      n.push_back(std::to_string(unresolved_uses_) + " <use> references were not found");
    if (sheet_.unsupported_rules()) {
      n.push_back(std::to_string(sheet_.unsupported_rules()) +
                  " CSS rules with selectors beyond type, .class and #id were ignored");
    }
  }

  const SvgReadOptions& options_;
  CurveBuilder builder_;
  StyleSheet sheet_;
  std::map<std::string, const XmlElement*> ids_;
  ViewBox vb_;  // the root's, for percentages
  SvgReading result_;
  size_t unresolved_uses_ = 0;
  size_t visits_ = 0;  // elements drawn, as max_visits counts them
  int line_ = 0;
};

}  // namespace

SvgReading read_svg(const std::string& text, const SvgReadOptions& options) {
  if (!(options.tolerance_mm > 0)) throw SvgError("the curve tolerance must be positive", 0);
  return Reader(options).read(text);
}

SvgReading load_svg(const std::string& path, const SvgReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SvgError("cannot read " + path, 0);
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw SvgError("cannot read " + path, 0);
  if (static_cast<size_t>(size) > options.max_bytes) {
    throw SvgError(path + " is " + std::to_string(static_cast<size_t>(size)) +
                       " bytes; the limit is " + std::to_string(options.max_bytes),
                   0);
  }
  in.seekg(0);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return read_svg(text, options);
  } catch (const SvgError& e) {
    throw SvgError(path + ": " + e.what(), e.line);
  }
}

}  // namespace svg
