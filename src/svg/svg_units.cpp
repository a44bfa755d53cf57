#include "svg_units.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

#include "svg_numbers.h"

namespace svg {

bool parse_length(const std::string& text, Length& out) {
  NumberScanner in(text);
  in.skip_space();
  double v;
  if (!in.number(v)) return false;
  std::string unit;
  while (!in.done() && !std::isspace(static_cast<unsigned char>(in.peek()))) {
    unit += static_cast<char>(std::tolower(static_cast<unsigned char>(in.next())));
  }
  in.skip_space();
  if (!in.done()) return false;
  static const char* const kUnits[] = {"", "px", "mm", "cm", "in", "pt", "pc", "em", "ex", "%"};
  if (std::find(std::begin(kUnits), std::end(kUnits), unit) == std::end(kUnits)) return false;
  out = {v, unit};
  return true;
}

double to_px(const Length& l, double percent_of) {
  const std::string& u = l.unit;
  if (u.empty() || u == "px") return l.value;
  if (u == "%") return l.value / 100 * percent_of;
  if (u == "em") return l.value * 16;  // the CSS default font size
  if (u == "ex") return l.value * 8;
  double mm = 0;
  to_mm(l, mm);
  return mm / kMmPerPx;
}

bool to_mm(const Length& l, double& mm) {
  const std::string& u = l.unit;
  double per;
  if (u.empty() || u == "px") {
    per = kMmPerPx;
  } else if (u == "mm") {
    per = 1;
  } else if (u == "cm") {
    per = 10;
  } else if (u == "in") {
    per = 25.4;
  } else if (u == "pt") {
    per = 25.4 / 72;
  } else if (u == "pc") {
    per = 25.4 / 6;
  } else if (u == "em") {
    per = 16 * kMmPerPx;
  } else if (u == "ex") {
    per = 8 * kMmPerPx;
  } else {
    return false;
  }
  mm = l.value * per;
  return true;
}

ViewBox parse_view_box(const std::string& text) {
  std::vector<double> v;
  if (!parse_number_list(text, v) || v.size() != 4) {
    throw ViewportError("viewBox must be four numbers, not '" + text.substr(0, 40) + "'");
  }
  if (!(v[2] > 0) || !(v[3] > 0)) throw ViewportError("viewBox width and height must be positive");
  return {v[0], v[1], v[2], v[3]};
}

Affine viewport_transform(const ViewBox& box, const std::string& par, double width, double height) {
  std::istringstream in(par);
  std::string align = "xmidymid", mode = "meet", word;
  if (in >> word) {
    if (word == "defer" && !(in >> word)) word = "xMidYMid";
    align.clear();
    for (char c : word) align += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (in >> word) mode = word;
  }
  const double sx = width / box.width, sy = height / box.height;
  if (align == "none") return Affine{sx, 0, 0, sy, -box.x * sx, -box.y * sy};
  if (align.size() != 8 || align[0] != 'x' || align[4] != 'y' ||
      (mode != "meet" && mode != "slice")) {
    throw ViewportError("unknown preserveAspectRatio '" + par + "'");
  }
  auto fraction = [&](const std::string& part) {
    if (part == "min") return 0.0;
    if (part == "mid") return 0.5;
    if (part == "max") return 1.0;
    throw ViewportError("unknown preserveAspectRatio '" + par + "'");
  };
  const double fx = fraction(align.substr(1, 3)), fy = fraction(align.substr(5, 3));
  const double s = mode == "meet" ? std::min(sx, sy) : std::max(sx, sy);
  const double tx = -box.x * s + (width - box.width * s) * fx;
  const double ty = -box.y * s + (height - box.height * s) * fy;
  return Affine{s, 0, 0, s, tx, ty};
}

}  // namespace svg
