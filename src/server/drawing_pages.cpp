#include "drawing_pages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "api_error.h"
#include "drawing_library.h"
#include "ink/simplify.h"
#include "plot/drawing_page.h"

namespace server {

using nlohmann::json;

namespace {

struct Request {
  int64_t id = 0;
  size_t page = 0;  // from 0
  plot::Placement placement;
  plot::Order order = plot::Order::kGreedy;
};

[[noreturn]] void refuse(const std::string& where, const std::string& what) {
  throw ApiError(400, where + ": " + what);
}

double number_in(const json& j, const std::string& where, double lo, double hi) {
  if (!j.is_number()) refuse(where, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "must be between %g and %g", lo, hi);
    refuse(where, range);
  }
  return v;
}

plot::Vec2 pair_in(const json& j, const std::string& where, double lo, double hi) {
  if (!j.is_array() || j.size() != 2) refuse(where, "must be [x, y] in mm");
  return {number_in(j[0], where + "[0]", lo, hi), number_in(j[1], where + "[1]", lo, hi)};
}

Request parse(const json& j, const std::string& where, size_t pages) {
  if (!j.is_object()) refuse(where, "must be an object {\"id\", \"at\", ...}");
  static const std::set<std::string> keys = {"id", "at", "scale", "fit", "rotate", "page", "order"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!keys.count(it.key())) refuse(where + "." + it.key(), "is not a placement field");
  }
  Request r;
  if (!j.contains("id") || !j["id"].is_number_integer())
    refuse(where + ".id", "must be the id of an uploaded drawing");
  r.id = j["id"].get<int64_t>();
  if (!j.contains("at")) refuse(where + ".at", "is missing: where the drawing's top-left goes");
  plot::Placement& p = r.placement;
  p.anchor = plot::Placement::Anchor::kBounds;
  p.at = pair_in(j["at"], where + ".at", -1e4, 1e4);
  if (j.contains("scale")) p.scale = number_in(j["scale"], where + ".scale", 1e-4, 1e3);
  if (j.contains("fit") && !j["fit"].is_null()) {
    p.fit = pair_in(j["fit"], where + ".fit", 1e-3, 1e4);
    if (!(p.fit->x > 0 && p.fit->y > 0)) refuse(where + ".fit", "must be a positive size");
  }
  if (j.contains("rotate"))
    p.rotate_degrees = number_in(j["rotate"], where + ".rotate", -3600, 3600);
  if (j.contains("page")) {
    if (!j["page"].is_number_integer() || j["page"].get<int64_t>() < 1)
      refuse(where + ".page", "must be a page number from 1");
    const auto page = static_cast<size_t>(j["page"].get<int64_t>());
    if (page > pages) {
      refuse(where + ".page", "there " + std::string(pages == 1 ? "is " : "are ") +
                                  std::to_string(pages) + " page" + (pages == 1 ? "" : "s"));
    }
    r.page = page - 1;
  }
  if (j.contains("order")) {
    if (!j["order"].is_string()) refuse(where + ".order", "must be none, greedy or 2opt");
    try {
      r.order = plot::order_from_string(j["order"].get<std::string>());
    } catch (const std::invalid_argument& e) {
      refuse(where + ".order", e.what());
    }
  }
  return r;
}

// The handwriting is already laid out on its page, so its "writer" hands that ink back as it is;
// at the page's origin, unturned, compose() leaves it where the layout put it.
class LaidOutPage : public plot::TextWriter {
 public:
  explicit LaidOutPage(const ink::Ink& ink) : ink_(ink) {}
  ink::Ink write(const plot::TextBlock&) override { return ink_; }

 private:
  const ink::Ink& ink_;
};

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The placed drawing as SVG path data, simplified: the UI draws it as a handle to drag, so a
// tenth of a millimetre is plenty and a large drawing stays a small answer.
std::string outline(const ink::Ink& placed) {
  ink::SimplifyOptions o;
  o.tolerance_mm = 0.1;
  o.min_segment_mm = 0.05;
  ink::Ink s = ink::simplify(placed, o);
  if (ink::point_count(s) > 20000) {
    o.tolerance_mm = o.min_segment_mm = 0.5;
    s = ink::simplify(placed, o);
  }
  std::string d;
  for (const ink::Stroke& st : s.strokes) {
    if (st.empty()) continue;
    d += "M" + mm(st[0].x) + " " + mm(st[0].y);
    if (st.size() == 1) d += "l0 0";
    for (size_t i = 1; i < st.size(); ++i) d += "L" + mm(st[i].x) + " " + mm(st[i].y);
  }
  return d;
}

}  // namespace

DrawingPages place_drawings(std::vector<ink::Ink> text_pages, double page_width_mm,
                            double page_height_mm, const json& placements,
                            DrawingLibrary& library) {
  DrawingPages out;
  out.pages = std::move(text_pages);
  if (out.pages.empty()) out.pages.emplace_back();
  if (placements.is_null()) return out;
  if (!placements.is_array()) throw ApiError(400, "'drawings' must be a list of placements");
  if (placements.size() > kMaxPlacedDrawings) {
    throw ApiError(413, "at most " + std::to_string(kMaxPlacedDrawings) + " drawings on a page");
  }
  // Every placement is checked, and every drawing found, before anything is composed.
  std::vector<Request> requests;
  std::vector<std::shared_ptr<const StoredDrawing>> drawings;
  for (size_t i = 0; i < placements.size(); ++i) {
    const std::string where = "drawings[" + std::to_string(i) + "]";
    requests.push_back(parse(placements[i], where, out.pages.size()));
    try {
      drawings.push_back(library.get(requests.back().id));
    } catch (const ApiError& e) {
      throw ApiError(e.status, where + ": " + e.what(), e.line);
    }
  }
  for (size_t p = 0; p < out.pages.size(); ++p) {
    plot::Page page;
    page.width_mm = page_width_mm;
    page.height_mm = page_height_mm;
    LaidOutPage writer(out.pages[p]);
    if (!out.pages[p].strokes.empty()) {
      plot::PageItem text;
      text.kind = plot::PageItem::Kind::kText;
      text.text.text = out.pages[p].text;
      text.text.at = {0, 0};
      page.items.push_back(std::move(text));
    }
    for (size_t i = 0; i < requests.size(); ++i) {
      if (requests[i].page != p) continue;
      const std::string label = "drawing " + std::to_string(i + 1) + " (" + drawings[i]->name + ")";
      plot::PageItem item;
      item.kind = plot::PageItem::Kind::kDrawing;
      item.drawing.source = drawings[i]->name;
      item.drawing.drawing = drawings[i]->drawing;
      item.drawing.placement = requests[i].placement;
      item.drawing.order = requests[i].order;
      // compose() places it the same way; placed here too for the box the UI shows and checks.
      ink::Ink placed;
      try {
        placed = plot::place(item.drawing.drawing.ink, item.drawing.placement);
      } catch (const std::invalid_argument& e) {
        refuse("drawings[" + std::to_string(i) + "]", e.what());
      }
      const ink::Box b = ink::bounds(placed);
      const double slack = 1e-6;
      const bool off =
          !b.empty && (b.min_x < -slack || b.min_y < -slack || b.max_x > page_width_mm + slack ||
                       b.max_y > page_height_mm + slack);
      if (off) {
        out.off_page.push_back(label + " reaches outside the " + mm(page_width_mm) + " x " +
                               mm(page_height_mm) + " mm page: x " + mm(b.min_x) + ".." +
                               mm(b.max_x) + ", y " + mm(b.min_y) + ".." + mm(b.max_y) + " mm");
      }
      for (const std::string& n : drawings[i]->drawing.notes) out.notes.push_back(label + ": " + n);
      out.drawings.push_back({{"index", i},
                              {"id", requests[i].id},
                              {"name", drawings[i]->name},
                              {"page", p + 1},
                              {"box", {b.min_x, b.min_y, b.max_x, b.max_y}},
                              {"off_page", off},
                              {"outline", outline(placed)}});
      page.items.push_back(std::move(item));
    }
    if (page.items.empty()) continue;
    // compose()'s notes number the items of its own page; the same facts (what a reader left
    // out, what reaches off the page) are said above with the drawing's place in the request.
    plot::Composition c = plot::compose(page, &writer);
    out.pen_up_before_mm += c.pen_up_before_mm;
    out.pen_up_after_mm += c.pen_up_after_mm;
    c.ink.text = out.pages[p].text;
    out.pages[p] = std::move(c.ink);
  }
  // In the order of the request, so the UI finds drawing i at index i.
  std::sort(out.drawings.begin(), out.drawings.end(),
            [](const json& a, const json& b) { return a["index"] < b["index"]; });
  return out;
}

}  // namespace server
