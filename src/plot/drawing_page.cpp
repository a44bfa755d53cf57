#include "drawing_page.h"

#include <cstdio>

#include "geometry.h"

namespace plot {

Order order_from_string(const std::string& name) {
  if (name == "none") return Order::kNone;
  if (name == "greedy") return Order::kGreedy;
  if (name == "2opt" || name == "2-opt") return Order::kTwoOpt;
  throw std::invalid_argument("unknown order '" + name + "' (none, greedy or 2opt)");
}

namespace {

Vec2 pen_at(const ink::Ink& ink, Vec2 fallback) {
  for (auto s = ink.strokes.rbegin(); s != ink.strokes.rend(); ++s) {
    if (!s->empty()) return {s->back().x, s->back().y};
  }
  return fallback;
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

Composition compose(const Page& page, TextWriter* writer) {
  Composition out;
  Vec2 pen{0, 0};  // the machine starts at the page's origin corner
  for (size_t i = 0; i < page.items.size(); ++i) {
    const PageItem& item = page.items[i];
    ink::Ink placed;
    if (item.kind == PageItem::Kind::kText) {
      if (!writer) throw std::invalid_argument("the page has text but no handwriting engine");
      const TextBlock& t = item.text;
      const ink::Ink written = writer->write(t);
      placed = written;
      const Affine m = Affine::translate(t.at.x, t.at.y) * Affine::rotate_degrees(t.rotate_degrees);
      for (ink::Stroke& s : placed.strokes) {
        for (ink::Point& p : s) {
          const Vec2 q = m.apply({p.x, p.y});
          p.x = q.x;
          p.y = q.y;
        }
      }
      if (!out.ink.text.empty()) out.ink.text += "\n";
      out.ink.text += t.text;
    } else {
      const PlacedDrawing& d = item.drawing;
      placed = place(d.drawing.ink, d.placement);
      for (const std::string& n : d.drawing.notes) out.notes.push_back(d.source + ": " + n);
      // Ordered where it lies on the page, from where the pen is after the previous item.
      OrderReport report;
      if (d.order != Order::kNone) {
        OrderOptions o;
        o.two_opt = d.order == Order::kTwoOpt;
        o.start = pen;
        placed = order_strokes(placed, o, &report);
      } else {
        report.pen_up_before_mm = report.pen_up_after_mm = pen_up_distance(placed, pen);
      }
      out.pen_up_before_mm += report.pen_up_before_mm;
      out.pen_up_after_mm += report.pen_up_after_mm;
    }
    const ink::Box b = ink::bounds(placed);
    if (!b.empty &&
        (b.min_x < 0 || b.min_y < 0 || b.max_x > page.width_mm || b.max_y > page.height_mm)) {
      const std::string what =
          item.kind == PageItem::Kind::kText ? "text block" : item.drawing.source;
      out.notes.push_back("item " + std::to_string(i + 1) + " (" + what + ") reaches outside the " +
                          mm(page.width_mm) + " x " + mm(page.height_mm) +
                          " mm page: " + mm(b.min_x) + ".." + mm(b.max_x) + " x " + mm(b.min_y) +
                          ".." + mm(b.max_y) + " mm");
    }
    pen = pen_at(placed, pen);
    for (ink::Stroke& s : placed.strokes) out.ink.strokes.push_back(std::move(s));
  }
  return out;
}

}  // namespace plot
