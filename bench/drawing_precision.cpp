#include "drawing_precision.h"

#include <stdexcept>

#include "machine/transform.h"
#include "precision.h"

namespace bench {

namespace {

const char* order_name(plot::Order o) {
  switch (o) {
    case plot::Order::kNone:
      return "none";
    case plot::Order::kGreedy:
      return "greedy";
    case plot::Order::kTwoOpt:
      return "2opt";
  }
  return "?";
}

}  // namespace

nlohmann::json run_drawing_precision(const machine::Profile& profile,
                                     const DrawingPrecisionOptions& options) {
  plot::PageItem item;
  item.kind = plot::PageItem::Kind::kDrawing;
  item.drawing.source = options.file;
  item.drawing.drawing = plot::load_drawing(options.file);
  // As `penscript plot FILE` with no placement: the SVG's own page is the paper.
  item.drawing.placement.anchor = plot::Placement::Anchor::kDocument;
  item.drawing.order = options.order;
  plot::Page page;  // A5
  page.items.push_back(std::move(item));
  const plot::Composition c = plot::compose(page, nullptr);
  if (c.ink.strokes.empty()) throw std::runtime_error(options.file + ": nothing to draw");
  const machine::Job job = machine::Transform(profile).build_job(c.ink);

  const VmPrecision m = measure_on_vm(c.ink, job, profile);
  nlohmann::json j = precision_json(m, c.ink, profile);
  j["benchmark"] = "precision";
  j["drawing"] = options.file;
  j["order"] = order_name(options.order);
  j["pen_up_before_mm"] = c.pen_up_before_mm;
  j["pen_up_after_mm"] = c.pen_up_after_mm;
  j["notes"] = c.notes;
  const ink::DeviationSample& w = m.plain_r.worst;
  j["worst"] = {{"distance_mm", w.distance_mm},
                {"x_mm", w.x},
                {"y_mm", w.y},
                {"stroke", w.stroke},
                {"kind", w.drawn ? "drawn point away from the drawing"
                                 : "point of the drawing the pen missed"}};
  return j;
}

}  // namespace bench
