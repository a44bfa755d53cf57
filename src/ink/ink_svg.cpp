#include "ink_svg.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ink {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  // Trim trailing zeros: smaller files, same picture.
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

}  // namespace

std::string to_svg(const std::vector<SvgLayer>& layers, const SvgOptions& options) {
  Box box;
  for (const SvgLayer& layer : layers) {
    if (!layer.ink) continue;
    Box b = bounds(*layer.ink);
    if (b.empty) continue;
    if (box.empty) {
      box = b;
    } else {
      box.min_x = std::min(box.min_x, b.min_x);
      box.min_y = std::min(box.min_y, b.min_y);
      box.max_x = std::max(box.max_x, b.max_x);
      box.max_y = std::max(box.max_y, b.max_y);
    }
  }
  double x0, y0, w, h;
  if (options.page_width_mm > 0 && options.page_height_mm > 0) {
    x0 = 0;
    y0 = 0;
    w = options.page_width_mm;
    h = options.page_height_mm;
  } else {
    if (box.empty) box = {0, 0, 10, 10, false};
    x0 = box.min_x - options.margin_mm;
    y0 = box.min_y - options.margin_mm;
    w = box.width() + 2 * options.margin_mm;
    h = box.height() + 2 * options.margin_mm;
  }
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w) << "mm\" height=\""
      << num(h) << "mm\" viewBox=\"" << num(x0) << " " << num(y0) << " " << num(w) << " " << num(h)
      << "\">\n";
  if (!options.background.empty()) {
    out << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(w)
        << "\" height=\"" << num(h) << "\" fill=\"" << options.background << "\"/>\n";
  }
  if (options.page_border) {
    out << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(w)
        << "\" height=\"" << num(h) << "\" fill=\"none\" stroke=\"#bbb\" stroke-width=\"0.3\"/>\n";
  }
  for (const SvgLayer& layer : layers) {
    if (!layer.ink) continue;
    out << "<g fill=\"none\" stroke=\"" << layer.color << "\" stroke-width=\""
        << num(layer.width_mm) << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if (layer.opacity < 1) out << " stroke-opacity=\"" << num(layer.opacity) << "\"";
    out << ">\n";
    for (const Stroke& s : layer.ink->strokes) {
      if (s.empty()) continue;
      out << "<path d=\"M" << num(s[0].x) << " " << num(s[0].y);
      // A single point is drawn as a dot (a zero-length segment with round caps).
      if (s.size() == 1) out << "l0 0";
      for (size_t i = 1; i < s.size(); ++i) out << "L" << num(s[i].x) << " " << num(s[i].y);
      out << "\"/>\n";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

std::string to_svg(const Ink& ink, const SvgOptions& options) {
  return to_svg(std::vector<SvgLayer>{SvgLayer{&ink}}, options);
}

void save_svg(const std::string& svg, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << svg;
  if (!out) throw std::runtime_error("failed writing " + path);
}

}  // namespace ink
