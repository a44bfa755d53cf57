#include "placement.h"

#include <cmath>
#include <cstdlib>

#include "geometry.h"

namespace plot {

namespace {

ink::Ink transformed(const ink::Ink& in, const Affine& m) {
  ink::Ink out = in;
  for (ink::Stroke& s : out.strokes) {
    for (ink::Point& p : s) {
      const Vec2 q = m.apply({p.x, p.y});
      p.x = q.x;
      p.y = q.y;
    }
  }
  return out;
}

bool positive(double v) {
  return std::isfinite(v) && v > 0;
}

}  // namespace

ink::Ink place(const ink::Ink& drawing, const Placement& p) {
  if (!std::isfinite(p.at.x) || !std::isfinite(p.at.y))
    throw std::invalid_argument("the position is not a number");
  if (!std::isfinite(p.rotate_degrees)) throw std::invalid_argument("the rotation is not a number");
  const Affine turn = Affine::rotate_degrees(p.rotate_degrees);
  double scale = p.scale;
  Vec2 centring{0, 0};
  if (p.fit) {
    if (!positive(p.fit->x) || !positive(p.fit->y))
      throw std::invalid_argument("the fit box must be positive");
    const ink::Box b = ink::bounds(transformed(drawing, turn));
    if (b.empty || (b.width() <= 0 && b.height() <= 0)) {
      scale = 1;
    } else {
      scale = std::min(b.width() > 0 ? p.fit->x / b.width() : INFINITY,
                       b.height() > 0 ? p.fit->y / b.height() : INFINITY);
      centring = {(p.fit->x - b.width() * scale) / 2, (p.fit->y - b.height() * scale) / 2};
    }
  } else if (!positive(scale)) {
    throw std::invalid_argument("the scale must be positive");
  }
  ink::Ink out = transformed(drawing, turn * Affine::scale(scale, scale));
  if (p.anchor == Placement::Anchor::kDocument && !p.fit) {
    ink::translate(out, p.at.x, p.at.y);
    return out;
  }
  const ink::Box b = ink::bounds(out);
  if (!b.empty) ink::translate(out, p.at.x + centring.x - b.min_x, p.at.y + centring.y - b.min_y);
  return out;
}

Vec2 parse_pair(const std::string& text, const std::string& what) {
  const size_t sep = text.find_first_of(",x");
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
      throw std::invalid_argument(what + " must be two numbers like 10,20, not '" + text + "'");
    }
    return v;
  };
  if (sep == std::string::npos) number("");
  return {number(text.substr(0, sep)), number(text.substr(sep + 1))};
}

}  // namespace plot
